// Plots are drawn by gnuplot (Debian package gnuplot-nox), fed a script on its standard input.
#pragma once

#include <string>

namespace offroad::scenarios {

// Throws InputError when gnuplot cannot be run, so that a command can refuse before it works.
void require_gnuplot(const std::string& option);

// Runs `script`, in which the output file is written as the token @OUTPUT@, producing `png_path`
// atomically. Throws std::runtime_error when gnuplot fails.
void run_gnuplot(const std::string& script, const std::string& png_path);

// A string quoted for a gnuplot script.
std::string gnuplot_quote(const std::string& text);

// Free text (names, titles) quoted so that the enhanced-text terminals print it as written: an
// underscore would otherwise start a subscript.
std::string gnuplot_text(const std::string& text);

}  // namespace offroad::scenarios
