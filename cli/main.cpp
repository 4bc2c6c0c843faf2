// sandfall: the command line. Parses the subcommand and turns every error into one line on
// stderr and an exit code (2 for bad usage or input, 1 for anything else).
#include <csignal>
#include <cstdio>
#include <iostream>
#include <vector>

#include "commands.h"
#include "sandfall/io.h"

#ifndef SANDFALL_VERSION
#define SANDFALL_VERSION "0.0.0"
#endif

namespace {

int Fail(int code, const std::string& message) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';  // CLI11 writes some messages on two lines
  std::fprintf(stderr, "sandfall: %s\n", sandfall::io::Printable(line).c_str());
  return code;
}

/// `sandfall [play] [SCENE] [--size WxH] ...`: without a command, the arguments are play's.
std::vector<char*> WithCommand(int argc, char** argv) {
  std::vector<char*> args(argv, argv + argc);
  static char play[] = "play";
  if (argc > 1) {
    const std::string first = argv[1];
    const bool top = first == "run" || first == "materials" || first == "bench" ||
                     first == "gallery" || first == "play" || first == "--help" || first == "-h" ||
                     first == "--help-all" || first == "--version";
    if (!top) args.insert(args.begin() + 1, play);
  }
  args.push_back(nullptr);
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sandfall;
  std::vector<char*> args = WithCommand(argc, argv);
  argc = static_cast<int>(args.size()) - 1;
  argv = args.data();
  CLI::App app{
      "sandfall: a falling-sand world. Paint sand, water, oil, cement and fire, and "
      "watch them fall, flow, burn and set.",
      "sandfall"};
  app.set_version_flag("--version", std::string("sandfall ") + SANDFALL_VERSION);
  app.require_subcommand(0, 1);
  app.footer("Run `sandfall COMMAND --help` for a command's options.");

  cli::RunOptions run;
  cli::AddRun(app, run);
  cli::MaterialsOptions materials;
  cli::AddMaterials(app, materials);
  cli::BenchOptions bench;
  cli::AddBench(app, bench);
  cli::GalleryOptions gallery;
  cli::AddGallery(app, gallery);
  cli::PlayCliOptions play;
  cli::AddPlay(app, play);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(2, e.what());
  }

  // A signal that ends the program also removes the temporary file it was writing. The
  // window (play, bench --app) handles SIGINT and SIGTERM itself, as a request to close.
  const bool window = app.got_subcommand("bench")
                          ? bench.app_frames > 0
                          : !app.got_subcommand("run") && !app.got_subcommand("materials") &&
                                !app.got_subcommand("gallery");
  if (window)
    io::RemoveTemporariesOnSignals({SIGHUP});
  else
    io::RemoveTemporariesOnSignals({SIGINT, SIGTERM, SIGHUP});

  try {
    if (app.got_subcommand("run")) return cli::Run(run);
    if (app.got_subcommand("materials")) return cli::Materials(materials);
    if (app.got_subcommand("bench")) return cli::Bench(bench);
    if (app.got_subcommand("gallery")) return cli::Gallery(gallery);
    return cli::Play(play);  // `sandfall` alone opens the game
  } catch (const cli::UsageError& e) {
    return Fail(2, e.what());
  } catch (const io::Error& e) {
    return Fail(e.kind == io::Error::Kind::kInput ? 2 : 1, e.what());
  } catch (const std::invalid_argument& e) {
    return Fail(2, e.what());
  } catch (const std::runtime_error& e) {
    return Fail(1, e.what());
  } catch (const std::bad_alloc&) {
    return Fail(1, "out of memory");
  } catch (const std::exception& e) {
    return Fail(1, e.what());
  }
}
