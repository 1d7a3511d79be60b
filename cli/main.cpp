// build/pendular: the workbench's command-line program.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cli/commands.hpp"
#include "cli/openmp_wait.hpp"
#include "config/config.hpp"
#include "engine/simulation.hpp"
#include "experiments/run_context.hpp"

int main(int argc, char** argv) {
  pendular::cli::choose_openmp_spin(argv);
  CLI::App app{"pendular: wet granular shear tests after Richefeu, El Youssoufi & Radjai, PRE 73, 051304 (2006)"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       fmt::format("pendular {} (git {})", PENDULAR_VERSION, pendular::run::pendular_revision()),
                       "The version and the git revision it was built from");
  // Every option shows its default in --help, read from the value it is bound to (never retyped).
  app.option_defaults()->always_capture_default();
  // One line per usage error, naming the option; --help still shows the full usage.
  app.failure_message([](const CLI::App*, const CLI::Error& e) { return std::string("pendular: ") + e.what() + "\n"; });
  std::function<int()> run;
  pendular::cli::register_bench(app, run);
  pendular::cli::register_capillary(app, run);
  pendular::cli::register_run(app, run);
  pendular::cli::register_theory(app, run);
  pendular::cli::register_analyze(app, run);
  pendular::cli::register_validate(app, run);
  pendular::cli::register_reproduce(app, run);
  pendular::cli::register_render(app, run);
  pendular::cli::register_plan(app, run);
  pendular::cli::refuse_meaningless_numbers(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  try {
    return run ? run() : 0;
  } catch (const pendular::config::ConfigError& e) {
    fmt::print(stderr, "pendular: {}\n", e.what());
    return 2;
  } catch (const pendular::SimulationFault& fault) {
    fmt::print(stderr, "pendular: the simulation stopped: {}\n", fault.what());
    return 3;
  } catch (const std::exception& e) {
    fmt::print(stderr, "pendular: error: {}\n", e.what());
    return 1;
  }
}
