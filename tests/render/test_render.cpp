#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "experiments/orchestrator.hpp"
#include "render/image.hpp"
#include "render/plots.hpp"
#include "render/renders.hpp"
#include "render/snapshot_scene.hpp"

using namespace pendular;
using namespace pendular::render;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

std::array<int, 3> eight_bit(const float (&c)[3]) {
  return {int(std::lround(c[0] * 255)), int(std::lround(c[1] * 255)), int(std::lround(c[2] * 255))};
}

// Within one level per channel: GL's float-to-byte rounding is not specified more tightly.
bool colour_is(const Image& image, const Eigen::Vector2d& at, const std::array<int, 3>& expected) {
  const auto p = image.pixel(int(at.x()), int(at.y()));
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(p[std::size_t(c)]) - expected[std::size_t(c)]) > 1) return false;
  return true;
}

std::size_t non_background(const Image& image, int y0, int y1) {
  std::size_t n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      if (p[0] != 255 || p[1] != 255 || p[2] != 255) ++n;
    }
  return n;
}

std::string bytes_of(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Two grains 2 mm apart at 5 mm height, one compressive bond between them, no cell.
SnapshotScene two_grains() {
  SnapshotScene s;
  s.position = {{-1e-3, 0, 5e-3}, {1e-3, 0, 5e-3}};
  s.radius = {0.9e-3, 0.9e-3};
  s.pairs = {{0, 1}};
  s.normal_force = {0.01};
  s.bond_volume = {1e-12};
  return s;
}
}  // namespace

TEST_CASE("a two-grain, one-bond network: the bond's pixels where it lies, background elsewhere", "[render]") {
  ViewOptions view;
  view.width = 400;
  view.height = 300;
  NetworkOptions network;
  network.kind = NetworkKind::compressive;
  network.max_width_px = 9;
  RenderStats stats;
  const Image drawn = render_network(two_grains(), network, view, &stats);
  const auto file = std::filesystem::temp_directory_path() / "pendular-two-grains.png";
  write_png(file, drawn);
  const Image image = read_png(file);  // what was written, read back
  REQUIRE(image.width == 400);
  REQUIRE(image.height == 300);
  REQUIRE(image.rgb == drawn.rgb);
  REQUIRE(stats.bonds_drawn == 1);
  const Eigen::Vector2d middle = stats.to_pixel({0, 0, 5e-3});
  // The front camera centres the scene horizontally.
  CHECK(middle.x() == Approx(200).margin(2));
  CHECK(colour_is(image, middle, eight_bit(colours::compressive)));
  CHECK(colour_is(image, stats.to_pixel({0.8e-3, 0, 5e-3}), eight_bit(colours::compressive)));
  // 9 px wide: 20 px above or below the axis is background, and so is the space beyond either end.
  const std::array<int, 3> white = eight_bit(colours::background);
  CHECK(colour_is(image, middle + Eigen::Vector2d(0, 20), white));
  CHECK(colour_is(image, middle - Eigen::Vector2d(0, 20), white));
  CHECK(colour_is(image, stats.to_pixel({-1.6e-3, 0, 5e-3}), white));
  CHECK(colour_is(image, stats.to_pixel({1.6e-3, 0, 5e-3}), white));
  // 2 mm of bond spans 2 mm / (metres per pixel).
  CHECK((stats.to_pixel({1e-3, 0, 5e-3}) - stats.to_pixel({-1e-3, 0, 5e-3})).norm() ==
        Approx(2e-3 / stats.metres_per_pixel).epsilon(1e-3));
  // The tensile image of the same scene has no bond to draw.
  network.kind = NetworkKind::tensile;
  const Image tensile = render_network(two_grains(), network, view, &stats);
  CHECK(stats.bonds_drawn == 0);
  CHECK(colour_is(tensile, middle, white));
}

TEST_CASE("a tensile bond is drawn in the tensile colour and a weak one is left out", "[render]") {
  SnapshotScene s = two_grains();
  s.position.push_back({0, 0, 7e-3});
  s.radius.push_back(0.9e-3);
  s.pairs.push_back({0, 2});
  s.normal_force = {-0.01, -0.001};  // mean |f| 0.0055: the second is below it
  s.bond_volume.push_back(1e-12);
  ViewOptions view;
  view.width = 400;
  view.height = 300;
  NetworkOptions network;
  network.kind = NetworkKind::tensile;
  RenderStats stats;
  const Image image = render_network(s, network, view, &stats);
  CHECK(stats.bonds_drawn == 1);
  CHECK(stats.bonds_left_out == 1);
  CHECK(stats.threshold_tensile == Approx(0.0055));
  CHECK(colour_is(image, stats.to_pixel({0, 0, 5e-3}), eight_bit(colours::tensile)));
  CHECK(colour_is(image, stats.to_pixel({-0.5e-3, 0, 6e-3}), eight_bit(colours::background)));
}

TEST_CASE("grains are drawn as shaded spheres with their silhouettes in place", "[render]") {
  ViewOptions view;
  view.width = 400;
  view.height = 300;
  RenderStats stats;
  const Image image = render_grains(two_grains(), GrainOptions{}, view, &stats);
  CHECK(stats.grains_drawn == 2);
  const auto centre =
      image.pixel(int(stats.to_pixel({-1e-3, -0.9e-3, 5e-3}).x()), int(stats.to_pixel({-1e-3, -0.9e-3, 5e-3}).y()));
  CHECK((centre[0] != 255 || centre[1] != 255 || centre[2] != 255));
  // Just outside a sphere's silhouette (5 % beyond its radius) is background; the gap between the two is too.
  CHECK(colour_is(image, stats.to_pixel({-1e-3 - 0.95e-3, 0, 5e-3}), eight_bit(colours::background)));
  CHECK(colour_is(image, stats.to_pixel({-1e-3, 0, 5e-3 + 0.95e-3}), eight_bit(colours::background)));
  CHECK(colour_is(image, stats.to_pixel({0, 0, 5e-3}), eight_bit(colours::background)));
}

TEST_CASE("a real snapshot: compressive and tensile networks differ, neither is blank, legends are drawn, bytes repeat",
          "[render]") {
  Manifest m = load_manifest(root / "tests/lab/tiny-shear.yaml", "quick");
  RunOptions options;
  options.out = std::filesystem::temp_directory_path() / "pendular-render-snapshot";
  std::filesystem::remove_all(options.out);
  REQUIRE(run_manifest(m, options).ran == 1);
  const auto case_path = case_file(m, expand_cases(m)[0], options.out);
  const SnapshotScene scene = store::load_snapshot_scene(case_path);
  REQUIRE(scene.cell.has_value());
  REQUIRE_FALSE(scene.pairs.empty());

  ViewOptions view;
  view.width = 600;
  view.height = 450;
  view.slab = Slab{0, 3e-3};
  NetworkOptions network;
  network.kind = NetworkKind::compressive;
  RenderStats c_stats, t_stats;
  const Image compressive = render_network(scene, network, view, &c_stats);
  network.kind = NetworkKind::tensile;
  const Image tensile = render_network(scene, network, view, &t_stats);
  CHECK(c_stats.bonds_drawn > 10);
  CHECK(t_stats.bonds_drawn > 10);
  CHECK(compressive.rgb != tensile.rgb);
  // The scene lies above the lid's shear arrow level down to the floor; the legend is the bottom band.
  const int floor_row = int(c_stats.to_pixel({0, 0, 0}).y());
  CHECK(non_background(compressive, 0, floor_row) > 2000);
  CHECK(non_background(tensile, 0, floor_row) > 2000);
  CHECK(non_background(compressive, floor_row + 20, compressive.height) > 500);
  CHECK(non_background(tensile, floor_row + 20, tensile.height) > 500);

  // The same snapshot rendered twice, each in a fresh context, writes the same bytes.
  const auto dir = options.out;
  write_png(dir / "a.png", render_network(scene, network, view));
  write_png(dir / "b.png", render_network(scene, network, view));
  CHECK(bytes_of(dir / "a.png") == bytes_of(dir / "b.png"));
  write_png(dir / "c.png", render_grains(scene, GrainOptions{GrainColouring::wet_coordination}, view));
  write_png(dir / "d.png", render_grains(scene, GrainOptions{GrainColouring::wet_coordination}, view));
  CHECK(bytes_of(dir / "c.png") == bytes_of(dir / "d.png"));
  CHECK(non_background(read_png(dir / "c.png"), 0, floor_row) > 20000);
}

TEST_CASE("image files: a PNG round-trips, and unreadable or unwritable paths are named", "[render]") {
  Image image(3, 2);
  for (std::size_t k = 0; k < image.rgb.size(); ++k) image.rgb[k] = std::uint8_t(k * 13);
  const auto file = std::filesystem::temp_directory_path() / "pendular-roundtrip.png";
  write_png(file, image);
  CHECK(read_png(file).rgb == image.rgb);
  CHECK_FALSE(std::filesystem::exists(file.string() + ".partial"));
  CHECK_THROWS_WITH(write_png("/nonexistent-dir/x.png", image),
                    Catch::Contains("/nonexistent-dir/x.png.partial: cannot open for writing"));
  CHECK_THROWS_WITH(read_png("/nonexistent-dir/x.png"), Catch::Contains("/nonexistent-dir/x.png: cannot open"));
  const auto bad = std::filesystem::temp_directory_path() / "pendular-not-a.png";
  std::ofstream(bad) << "not a png";
  CHECK_THROWS_WITH(read_png(bad), Catch::Contains(bad.string()));
}

TEST_CASE("a figure's names reach gnuplot as text: no shell, no backquote, no pipe runs", "[render][hostile]") {
  // A folder, a data file and titles as a hostile case id would make them; gnuplot must be installed.
  const auto base = std::filesystem::temp_directory_path() / "pendular-hostile-figure";
  std::filesystem::remove_all(base);
  const auto folder = base / "r$(touch pwned-by-folder) \"q\" 'x'";
  std::filesystem::create_directories(folder);
  const auto csv = folder / "<touch pwned-by-pipe.csv";
  plots::write_csv(csv, "x,y", {{1, 2}, {2, 3}});
  plots::Figure f;
  f.output = folder / "fig`touch pwned-by-name`";
  f.title = "`touch pwned-by-title` it's \"quoted\"\nset output '/tmp/pwned'";
  f.x_label = "@GPVAL_PWD `touch pwned-by-label`";
  f.y_label = f.x_label.substr(0, 1);  // (a literal here trips GCC 12's false -Wrestrict)
  f.curves.push_back({csv, 1, 2, "`touch pwned-by-curve` 'a'", "linespoints"});
  f.references.push_back({2.5, "`touch pwned-by-reference`"});
  REQUIRE_NOTHROW(plots::draw(f));
  CHECK(std::filesystem::file_size(f.output.string() + ".png") > 1000);
  std::size_t pwned = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(base))
    pwned += entry.path().filename().string().rfind("pwned", 0) == 0;
  for (const char* place : {"pwned-by-folder", "pwned-by-pipe.csv", "pwned-by-title", "/tmp/pwned"})
    CHECK_FALSE(std::filesystem::exists(std::filesystem::path(place)));
  CHECK(pwned == 0);
  std::filesystem::remove_all(base);
}

TEST_CASE("error bars: a curve's error column reaches gnuplot's using clause and draws", "[render]") {
  // Fig. 10's points and c(w) carry their standard errors as a third column; gnuplot must be installed.
  const auto base = std::filesystem::temp_directory_path() / "pendular-error-bars";
  std::filesystem::remove_all(base);
  std::filesystem::create_directories(base);
  const auto csv = base / "points.csv";
  plots::write_csv(csv, "x,y,y_error", {{1, 2, 0.5}, {2, 3, 0.25}, {3, 3.5, 0.1}});
  plots::Figure f;
  f.output = base / "bars";
  const std::string label("error bars");  // assigned as a string: a literal here trips GCC 12's false -Wrestrict
  f.title = f.x_label = f.y_label = label;
  f.curves.push_back({csv, 1, 2, "with bars", "yerrorbars pointsize 1.5", 0, 3});
  f.curves.push_back({csv, 1, 2, "without", "lines"});
  REQUIRE_NOTHROW(plots::draw(f));
  CHECK(std::filesystem::file_size(f.output.string() + ".png") > 1000);
  std::ifstream script(f.output.string() + ".gp");
  const std::string text((std::istreambuf_iterator<char>(script)), std::istreambuf_iterator<char>());
  CHECK(text.find("using 1:2:3 with yerrorbars") != std::string::npos);
  CHECK(text.find("using 1:2 with lines") != std::string::npos);  // no error column: two columns, as before
  std::filesystem::remove_all(base);
}
