// make_experiments: writes each experiment of the catalogue (tools/experiments.h) at its usual
// size as a replay in OUTDIR, which `sandfall play --replay` and `sandfall run --replay` open.
// Usage: make_experiments OUTDIR, or make_experiments --list (name|title|what to see, a line
// each, for scripts/experiments-sheet.sh). The committed replays were made with it.
#include <cstdio>
#include <exception>
#include <string>

#include "experiments.h"
#include "sandfall/io.h"

int main(int argc, char** argv) {
  using namespace sandfall;
  if (argc != 2) {
    std::fprintf(stderr, "usage: make_experiments OUTDIR | --list\n");
    return 2;
  }
  const std::string arg = argv[1];
  try {
    for (const experiments::Experiment& e : experiments::Catalogue()) {
      if (arg == "--list") {
        std::printf("%.*s|%.*s|%.*s\n", static_cast<int>(e.name.size()), e.name.data(),
                    static_cast<int>(e.title.size()), e.title.data(),
                    static_cast<int>(e.expect.size()), e.expect.data());
        continue;
      }
      io::SaveReplay(arg + "/" + std::string(e.name) + ".replay", experiments::Build(e),
                     *io::DefaultMaterials());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_experiments: %s\n", e.what());
    return 1;
  }
  return 0;
}
