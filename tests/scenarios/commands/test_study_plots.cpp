// The study plot (scenarios/commands/study_plots.h): its labels of grid values.
#include <gtest/gtest.h>

#include "scenarios/commands/study_plots.h"

using offroad::scenarios::label_of_value;

// A grid value given as a file path is labelled by the file's name (issue 11: a soil given as a path
// filled the legend with its whole path); other values as written.
TEST(StudyPlot, APathValueIsLabelledByItsFileName) {
  EXPECT_EQ(label_of_value("../soils/my-loam.yaml"), "my-loam");
  EXPECT_EQ(label_of_value("/data/soils/wet clay.yaml"), "wet clay");
  EXPECT_EQ(label_of_value("clay.yaml"), "clay");
  EXPECT_EQ(label_of_value("lete-sand"), "lete-sand");
  EXPECT_EQ(label_of_value("8.4 kN"), "8.4 kN");
}
