// offroad-key-tables FILE.md: rewrites the generated key tables of FILE.md (docs/scenarios.md) from
// the field lists, so that the docs say what the loaders read. Exit 0 when FILE.md is up to date or
// was rewritten (one line says which), 1 when it cannot be read or written.
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>

#include "scenarios/spec/key_tables.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: offroad-key-tables FILE.md\n");
    return 1;
  }
  const std::string path = argv[1];
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read the file");
    std::stringstream text;
    text << in.rdbuf();
    const std::string fresh = offroad::scenarios::with_fresh_key_tables(text.str());
    if (fresh == text.str()) {
      std::printf("%s: key tables up to date\n", path.c_str());
      return 0;
    }
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << fresh;
    out.close();
    if (!out) throw std::runtime_error("cannot write the file");
    std::printf("%s: key tables rewritten\n", path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "offroad-key-tables: error: %s: %s\n", path.c_str(), e.what());
    return 1;
  }
}
