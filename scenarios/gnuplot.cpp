#include "scenarios/gnuplot.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "scenarios/output_file.h"
#include "scenarios/yaml_reader.h"

namespace offroad::scenarios {

void require_gnuplot(const std::string& option) {
  if (std::system("gnuplot --version > /dev/null 2>&1") != 0)
    throw InputError("offroad: error: " + option + ": gnuplot is not installed (Debian package gnuplot-nox)");
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string gnuplot_text(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    if (c == '_' || c == '^' || c == '@' || c == '&' || c == '~' || c == '{' || c == '}') escaped += '\\';
    escaped += c;
  }
  return gnuplot_quote(escaped);
}

void run_gnuplot(const std::string& script, const std::string& png_path) {
  const std::string tmp = temporary_beside(png_path);
  std::string body = script;
  for (std::size_t pos; (pos = body.find("@OUTPUT@")) != std::string::npos;) body.replace(pos, 8, gnuplot_quote(tmp));
  // gnuplot's messages are kept aside and shown only if it fails: its warnings about a flat
  // curve (a quantity that stays zero in a run) are no news to the user.
  const std::string log = tmp + ".log";
  FILE* pipe = ::popen(("gnuplot > '" + log + "' 2>&1").c_str(), "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  std::fwrite(body.data(), 1, body.size(), pipe);
  const int status = ::pclose(pipe);
  std::error_code ec;
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::ifstream in(log);
    std::string first_line;
    std::getline(in, first_line);
    std::filesystem::remove(tmp, ec);
    std::filesystem::remove(log, ec);
    throw std::runtime_error("gnuplot failed drawing " + png_path + (first_line.empty() ? "" : ": " + first_line));
  }
  std::filesystem::remove(log, ec);
  commit_file(tmp, png_path);
}

}  // namespace offroad::scenarios
