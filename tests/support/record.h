// Tests print nothing: a measured figure goes to the test report (--gtest_output=xml) as a
// property of the running test, formatted like printf.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

namespace offroad::test {

template <class... Args>
void record(const std::string& key, const char* format, Args... values) {
  char text[256];
  std::snprintf(text, sizeof text, format, values...);
  ::testing::Test::RecordProperty(key, text);
}

}  // namespace offroad::test
