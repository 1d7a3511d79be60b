// `pendular render`: off-screen images of a stored snapshot, its force network (Fig. 11) or its grains.
#include <fmt/core.h>

#include <chrono>
#include <cstdlib>
#include <numeric>

#include "cli/commands.hpp"
#include "config/config.hpp"
#include "render/image.hpp"
#include "render/program.hpp"
#include "render/renders.hpp"
#include "render/snapshot_scene.hpp"

namespace pendular::cli {
namespace {

struct RenderOptions {
  std::string case_file;
  std::string what = "network";
  std::string network = "all";
  std::string colour = "size";
  long snapshot = -1;
  std::string slab, size = "1200x900", camera = "front", out, sequence;
  double cutaway = std::nan("");
  double azimuth = -60, elevation = 25, weak_fraction = 1.0;
  int supersample = 2;
};

// "3.3" (mm) or "3.3 mm" / "0.0033 m": a length with an optional unit, millimetres when bare.
double length_mm_default(const std::string& text, const std::string& option) {
  const auto first = text.find_first_not_of(" ");
  if (first == std::string::npos) throw CLI::ValidationError(option, "empty length");
  const std::string t = text.substr(first);
  std::size_t used = 0;
  try {
    const double bare = std::stod(t, &used);
    if (t.find_first_not_of(" ", used) == std::string::npos) return bare * 1e-3;
    return config::parse_quantity(t, config::Quantity::length);
  } catch (const std::exception&) {
    throw CLI::ValidationError(option, "expected a length such as 3.3 (mm) or '3.3 mm', got '" + text + "'");
  }
}

// Parse-time checks, so that a malformed value is a usage error (exit 2) named by CLI11.
const CLI::Validator size_format(
    [](std::string& input) -> std::string {
      int w = 0, h = 0;
      char x = 0, extra = 0;
      if (std::sscanf(input.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 200 ||
          h < 200 || w > 8192 || h > 8192)
        return "expected WxH with 200 <= W, H <= 8192, got '" + input + "'";
      return {};
    },
    "WxH");

const CLI::Validator slab_format(
    [](std::string& input) -> std::string {
      const auto colon = input.find(':');
      if (colon == std::string::npos) return "expected Y0:THICKNESS, e.g. 0:3.3 (mm), got '" + input + "'";
      try {
        length_mm_default(input.substr(0, colon), "--slab");
        if (!(length_mm_default(input.substr(colon + 1), "--slab") > 0))
          return "the thickness must be positive, got '" + input + "'";
      } catch (const CLI::ValidationError&) {
        return "expected a length such as 3.3 (mm) or '3.3 mm' on each side of ':', got '" + input + "'";
      }
      return {};
    },
    "Y0:THICKNESS");

render::ViewOptions view_options(const RenderOptions& o, const render::SnapshotScene& scene) {
  render::ViewOptions view;
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(o.size.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w < 200 ||
      h < 200 || w > 8192 || h > 8192)
    throw CLI::ValidationError("--size", "expected WxH with 200 <= W, H <= 8192, got '" + o.size + "'");
  view.width = w;
  view.height = h;
  view.supersample = o.supersample;
  if (std::size_t(w) * std::size_t(o.supersample) > 16384 || std::size_t(h) * std::size_t(o.supersample) > 16384)
    throw CLI::ValidationError("--supersample", "size x supersample must stay within 16384 pixels a side");
  view.camera = o.camera == "top"     ? render::CameraKind::top
                : o.camera == "orbit" ? render::CameraKind::orbit
                                      : render::CameraKind::front;
  view.azimuth_deg = o.azimuth;
  view.elevation_deg = o.elevation;
  if (!o.slab.empty()) {
    const auto colon = o.slab.find(':');
    if (colon == std::string::npos)
      throw CLI::ValidationError("--slab", "expected Y0:THICKNESS, e.g. 0:3.3 (mm), got '" + o.slab + "'");
    const double thickness = length_mm_default(o.slab.substr(colon + 1), "--slab");
    if (!(thickness > 0)) throw CLI::ValidationError("--slab", "the thickness must be positive, got '" + o.slab + "'");
    view.slab = render::Slab{length_mm_default(o.slab.substr(0, colon), "--slab"), thickness};
  } else if (o.what == "network" && view.camera == render::CameraKind::front && !scene.radius.empty()) {
    // Fig. 11's "thin vertical layer": two mean diameters around the cell's axis unless told otherwise.
    const double mean_radius =
        std::accumulate(scene.radius.begin(), scene.radius.end(), 0.0) / double(scene.radius.size());
    view.slab = render::Slab{0.0, 4 * mean_radius};
  }
  if (!std::isnan(o.cutaway)) view.cutaway_y = o.cutaway * 1e-3;
  return view;
}

std::string default_stem(const RenderOptions& o, long snapshot) {
  const std::filesystem::path f(o.case_file);
  return f.stem().string() + fmt::format("-snapshot-{:03d}-{}", snapshot, o.what);
}

// Renders one snapshot to `stem`(-kind).png; returns the files written.
std::vector<std::string> render_one(const RenderOptions& o, long index, const std::string& stem, bool all_kinds) {
  const render::SnapshotScene scene = store::load_snapshot_scene(o.case_file, index);
  const render::ViewOptions view = view_options(o, scene);
  std::vector<std::string> written;
  auto save = [&](const render::Image& image, const std::string& file, const render::RenderStats& stats) {
    const std::filesystem::path parent = std::filesystem::path(file).parent_path();
    if (!parent.empty()) std::filesystem::create_directories(parent);
    render::write_png(file, image);
    if (o.what == "network")
      fmt::print("wrote {} ({}x{}): {} bonds drawn, {} weaker left out; rendered in {:.2f} s\n", file, image.width,
                 image.height, stats.bonds_drawn, stats.bonds_left_out, stats.seconds);
    else
      fmt::print("wrote {} ({}x{}): {} grains drawn; rendered in {:.2f} s\n", file, image.width, image.height,
                 stats.grains_drawn, stats.seconds);
    written.push_back(file);
  };
  if (o.what == "grains") {
    render::GrainOptions g;
    g.colour = o.colour == "displacement" ? render::GrainColouring::displacement
               : o.colour == "wet"        ? render::GrainColouring::wet_coordination
                                          : render::GrainColouring::size;
    render::RenderStats stats;
    const render::Image image = render::render_grains(scene, g, view, &stats);
    save(image, stem + ".png", stats);
    return written;
  }
  std::vector<std::pair<render::NetworkKind, std::string>> kinds;
  if (all_kinds)
    kinds = {{render::NetworkKind::compressive, "-compressive"},
             {render::NetworkKind::tensile, "-tensile"},
             {render::NetworkKind::combined, "-combined"}};
  else
    kinds = {{o.network == "compressive" ? render::NetworkKind::compressive
              : o.network == "tensile"   ? render::NetworkKind::tensile
                                         : render::NetworkKind::combined,
              ""}};
  for (const auto& [kind, suffix] : kinds) {
    render::NetworkOptions n;
    n.kind = kind;
    n.weak_fraction = o.weak_fraction;
    render::RenderStats stats;
    const render::Image image = render::render_network(scene, n, view, &stats);
    save(image, stem + suffix + ".png", stats);
  }
  return written;
}

int run_render(const RenderOptions& o) {
  const std::size_t count = store::snapshot_count(o.case_file);
  if (!o.sequence.empty()) {
    // One frame per stored snapshot; an animation only with a Debian-packaged encoder (ffmpeg) present.
    const bool all = false;
    for (std::size_t n = 0; n < count; ++n)
      render_one(o, long(n), (std::filesystem::path(o.sequence) / fmt::format("frame-{:03d}", n)).string(), all);
    if (count == 0) throw std::runtime_error(o.case_file + ": no snapshot stored");
    if (programs::find_on_path("ffmpeg")) {
      const std::filesystem::path folder = std::filesystem::absolute(o.sequence);
      const std::filesystem::path movie = folder / "sequence.mp4";
      // An argument vector in the frames' folder: no shell reads the folder's name.
      const int status = programs::run({"ffmpeg", "-nostdin", "-loglevel", "error", "-y", "-framerate", "2", "-i",
                                        "./frame-%03d.png", "-pix_fmt", "yuv420p", "./sequence.mp4"},
                                       folder, "sequence.ffmpeg.log");
      if (status != 0)
        throw std::runtime_error(fmt::format("ffmpeg could not encode {} (exit {}; see {})", movie.string(), status,
                                             (folder / "sequence.ffmpeg.log").string()));
      std::filesystem::remove(folder / "sequence.ffmpeg.log");
      fmt::print("wrote {} ({} frames)\n", movie.string(), count);
    } else {
      fmt::print("{} frames in {}; no animation (ffmpeg is not installed; `apt-get install ffmpeg` adds one)\n", count,
                 o.sequence);
    }
    return 0;
  }
  const long index = o.snapshot < 0 ? long(count) + o.snapshot : o.snapshot;
  std::string stem = o.out.empty() ? default_stem(o, index) : o.out;
  if (stem.size() > 4 && stem.substr(stem.size() - 4) == ".png") stem.resize(stem.size() - 4);
  render_one(o, o.snapshot, stem, o.what == "network" && o.network == "all");
  return 0;
}

}  // namespace

void register_render(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* cmd =
      app.add_subcommand("render", "Off-screen image of a stored snapshot: its force network (Fig. 11) or its grains");
  cmd->footer(
      "Example (the tensile network of the last snapshot of a yield-loci case):\n  build/pendular render "
      "results/yield-loci/sigma-300Pa_w-0.01.h5 --network tensile --out tensile.png");
  cmd->add_option("case_file", o->case_file, "a case file (DIR/<experiment>/<case>.h5) holding snapshots")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--what", o->what, "network (bonds, width ~ |f_n|) or grains (lit spheres)")
      ->check(CLI::IsMember({"network", "grains"}));
  cmd->add_option("--network", o->network,
                  "which network: compressive, tensile, combined, or all three as -compressive/-tensile/-combined.png")
      ->check(CLI::IsMember({"compressive", "tensile", "combined", "all"}));
  cmd->add_option("--colour", o->colour,
                  "grain colouring: size, displacement (since the first snapshot) or wet (bonds per grain)")
      ->check(CLI::IsMember({"size", "displacement", "wet"}));
  cmd->add_option("--snapshot", o->snapshot, "snapshot index; negative counts from the end (-1: the last)");
  cmd->add_option("--slab", o->slab,
                  "keep a slab Y0:THICKNESS along y (mm unless a unit is given; network default: 0:2<d>, the paper's "
                  "thin layer)")
      ->check(slab_format);
  cmd->add_option("--cutaway", o->cutaway, "keep only y >= this (mm): the front half cut away");
  cmd->add_option("--camera", o->camera, "front (looking along +y, orthographic), top, or orbit (perspective)")
      ->check(CLI::IsMember({"front", "top", "orbit"}));
  cmd->add_option("--azimuth", o->azimuth, "orbit camera azimuth around the cell axis, degrees");
  cmd->add_option("--elevation", o->elevation, "orbit camera elevation, degrees")->check(CLI::Range(-89.0, 89.0));
  cmd->add_option("--size", o->size, "image size WxH in pixels")->check(size_format);
  cmd->add_option("--supersample", o->supersample, "draw at N times the size and filter down (anti-aliasing)")
      ->check(CLI::Range(1, 4));
  cmd->add_option("--weak-fraction", o->weak_fraction,
                  "leave out bonds with |f_n| below this fraction of the mean of their kind")
      ->check(CLI::Range(0.0, 100.0));
  cmd->add_option("--out", o->out,
                  "output PNG (with --network all, -compressive/-tensile/-combined are added before .png)");
  cmd->add_option("--sequence", o->sequence, "render every snapshot to DIR/frame-NNN.png instead");
  cmd->callback([o, &run] { run = [o] { return run_render(*o); }; });
}

}  // namespace pendular::cli
