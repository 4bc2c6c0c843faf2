// sandfall: the command line. Parses the subcommand and turns every error into one line on
// stderr and an exit code (2 for bad usage or input, 1 for anything else).
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "sandfall/io.h"

#ifndef SANDFALL_VERSION
#define SANDFALL_VERSION "0.0.0"
#endif

namespace {

int Fail(int code, const std::string& message) {
  std::string line = message;
  for (char& c : line)
    if (c == '\n') c = ' ';
  std::fprintf(stderr, "sandfall: %s\n", line.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace sandfall;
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

  try {
    if (app.got_subcommand("run")) return cli::Run(run);
    if (app.got_subcommand("materials")) return cli::Materials(materials);
    if (app.got_subcommand("bench")) return cli::Bench(bench);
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
