#pragma once
// Subcommands of build/pendular; each registers its options and returns its exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace pendular::cli {

// Adds `bench` to the app; the callback stored in `run` executes it after parsing.
void register_bench(CLI::App& app, std::function<int()>& run);

}  // namespace pendular::cli
