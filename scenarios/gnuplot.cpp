#include "scenarios/gnuplot.h"

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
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

void run_gnuplot(const std::string& script, const std::string& png_path) {
  const std::string tmp = temporary_beside(png_path);
  std::string body = script;
  for (std::size_t pos; (pos = body.find("@OUTPUT@")) != std::string::npos;) body.replace(pos, 8, gnuplot_quote(tmp));
  FILE* pipe = ::popen("gnuplot 1>&2", "w");
  if (pipe == nullptr) throw std::runtime_error("cannot start gnuplot");
  std::fwrite(body.data(), 1, body.size(), pipe);
  const int status = ::pclose(pipe);
  if (status != 0 || !std::filesystem::exists(tmp)) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("gnuplot failed drawing " + png_path);
  }
  commit_file(tmp, png_path);
}

}  // namespace offroad::scenarios
