// Render timing at the paper's scale: a 16,700-grain sample in the 46 mm cell (grains on a jittered
// lattice, bonds between lattice neighbours with random forces), drawn as the report draws it.
// Usage: build/tests/bench/render_bench [grains] [WxH]. Prints seconds per image; no pass/fail.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "render/renders.hpp"

using namespace pendular::render;

int main(int argc, char** argv) {
  const long grains = argc > 1 ? std::atol(argv[1]) : 16700;
  int width = 1200, height = 900;
  if (argc > 2) std::sscanf(argv[2], "%dx%d", &width, &height);
  const double radius = 23e-3, lower = 15e-3, height_sample = 25e-3;
  const double volume = std::numbers::pi * radius * radius * height_sample;
  const double spacing = std::cbrt(volume / (1.15 * double(grains)));  // the lattice loses some cells at the wall
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> jitter(-0.05 * spacing, 0.05 * spacing);
  std::exponential_distribution<double> force(100.0);
  const double size_classes[3] = {0.5, 0.4, 0.3};  // x spacing
  SnapshotScene scene;
  const int n = int(std::ceil(2 * radius / spacing)), layers = int(height_sample / spacing);
  std::vector<long> at(std::size_t(n * n * layers), -1);
  for (int k = 0; k < layers && long(scene.position.size()) < grains; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = -radius + (i + 0.5) * spacing, y = -radius + (j + 0.5) * spacing;
        if (std::hypot(x, y) > radius - 0.5 * spacing || long(scene.position.size()) >= grains) continue;
        at[std::size_t((k * n + j) * n + i)] = long(scene.position.size());
        scene.position.push_back({x + jitter(random), y + jitter(random), (k + 0.5) * spacing + jitter(random)});
        scene.radius.push_back(size_classes[scene.position.size() % 3] * spacing);
      }
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const long a = at[std::size_t((k * n + j) * n + i)];
        if (a < 0) continue;
        const int next[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
        for (const auto& d : next) {
          const int ii = i + d[0], jj = j + d[1], kk = k + d[2];
          if (ii >= n || jj >= n || kk >= layers) continue;
          const long b = at[std::size_t((kk * n + jj) * n + ii)];
          if (b < 0) continue;
          scene.pairs.push_back({a, b});
          const double f = force(random);
          scene.normal_force.push_back(scene.pairs.size() % 3 == 0 ? -0.3 * f : f);
          scene.bond_volume.push_back(scene.pairs.size() % 2 ? 1e-12 : 0.0);
        }
      }
  scene.cell = CellOutline{radius, lower, 25e-3, 2e-3, height_sample};
  scene.label = "render bench";
  fmt::print("render bench: {} grains, {} pairs, {}x{} (supersampled 2x)\n", scene.position.size(), scene.pairs.size(),
             width, height);
  auto time = [&](const char* what, auto&& draw) {
    const auto t0 = std::chrono::steady_clock::now();
    const Image image = draw();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print("  {:<44} {:6.2f} s  ({}x{})\n", what, s, image.width, image.height);
  };
  ViewOptions view;
  view.width = width;
  view.height = height;
  time("grains, front camera, whole sample", [&] { return render_grains(scene, GrainOptions{}, view); });
  ViewOptions orbit = view;
  orbit.camera = CameraKind::orbit;
  time("grains, orbit camera, whole sample", [&] { return render_grains(scene, GrainOptions{}, orbit); });
  ViewOptions slab = view;
  slab.slab = Slab{0, 3.3e-3};
  time("network (combined), slab 3.3 mm", [&] { return render_network(scene, NetworkOptions{}, slab); });
  NetworkOptions all;
  all.weak_fraction = 0;
  time("network (combined), every bond, no slab", [&] { return render_network(scene, all, view); });
  return 0;
}
