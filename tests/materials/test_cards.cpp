#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <sys/stat.h>

#include "config/card.hpp"
#include "config/config.hpp"

using namespace pendular;

namespace {
const std::filesystem::path cards = std::filesystem::path(PENDULAR_SOURCE_DIR) / "materials" / "cards";

std::filesystem::path write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("pendular-test-" + name);
  std::ofstream(path) << text;
  return path;
}

const char* good_card = R"(name: test
grains:
  density: 2.5 g/cm^3
  friction: 0.4
  size_distribution:
    basis: volume
    classes:
      - {diameter: 2 mm, fraction: 0.5}
      - {diameter: 1 mm, fraction: 0.5}
liquid:
  surface_tension: 72.8 mN/m
  contact_angle: 0 deg
  density: 1000 kg/m^3
)";
}  // namespace

TEST_CASE("every card in materials/cards loads", "[materials]") {
  for (const char* name : {"simulation-mix.yaml", "sand.yaml", "gb1.yaml", "gb2.yaml", "gb3.yaml"}) {
    CAPTURE(name);
    const MaterialCard card = load_material_card(cards / name);
    CHECK_FALSE(card.name.empty());
    CHECK(card.grain_density > 1000.0);
    CHECK(card.paper.saturated_cohesion.has_value());
  }
}

TEST_CASE("units convert at parse time", "[materials]") {
  const MaterialCard card = load_material_card(write_temp("good.yaml", good_card));
  CHECK(card.grain_density == Approx(2500.0));
  CHECK(card.liquid.surface_tension == Approx(0.0728));
  CHECK(card.sizes.classes[0].diameter == Approx(2e-3));
  CHECK(config::parse_quantity("30 deg", config::Quantity::angle) == Approx(0.5235987756));
  CHECK(config::parse_quantity("1.5", config::Quantity::length) == 1.5);  // plain numbers are SI
}

TEST_CASE("polydispersity factor s from the cards matches Table II", "[materials]") {
  // s = <d^1/2><d><d^3/2>/<d^3> over the number distribution (docs/experiments.md, Table II): simulation mix 0.796,
  // GB1 (uniform 0.4-0.5 mm) 0.989, GB2 (uniform 0.4-0.8 mm) 0.908, GB3 1, sand (reconstructed) 0.500.
  CHECK(polydispersity_factor(load_material_card(cards / "simulation-mix.yaml").sizes) == Approx(0.796).margin(0.0015));
  CHECK(polydispersity_factor(load_material_card(cards / "gb1.yaml").sizes) == Approx(0.989).margin(0.001));
  CHECK(polydispersity_factor(load_material_card(cards / "gb2.yaml").sizes) == Approx(0.908).margin(0.001));
  CHECK(polydispersity_factor(load_material_card(cards / "gb3.yaml").sizes) == Approx(1.0));
  const MaterialCard sand = load_material_card(cards / "sand.yaml");
  CHECK(sand.reconstructed_sizes);
  CHECK(polydispersity_factor(sand.sizes) == Approx(0.50).margin(0.001));
  CHECK(sand.sizes.number_mean_diameter() == Approx(0.16e-3).epsilon(1e-3));
  // The simulation mix's <d> = 1.65 mm is the volume-weighted mean; its number mean is 1.30 mm.
  const MaterialCard mix = load_material_card(cards / "simulation-mix.yaml");
  CHECK(mix.sizes.volume_mean_diameter() == Approx(1.65e-3).epsilon(0.01));
  CHECK(mix.sizes.number_mean_diameter() == Approx(1.30e-3).epsilon(0.01));
}

namespace {
// Loads `text` as a card and returns the error message.
std::string card_error(const std::string& name, const std::string& text) {
  try {
    load_material_card(write_temp(name, text));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}
}  // namespace

TEST_CASE("bad cards give errors naming file, line, key and what was expected", "[materials]") {
  SECTION("unknown key") {
    const auto e = card_error("unknown.yaml", replace(good_card, "  friction: 0.4", "  friction: 0.4\n  colour: red"));
    CHECK_THAT(e, Catch::Contains("pendular-test-unknown.yaml:5: grains.colour: unknown key"));
  }
  SECTION("missing key") {
    const auto e = card_error("missing.yaml", replace(good_card, "  density: 1000 kg/m^3\n", ""));
    CHECK_THAT(e, Catch::Contains("liquid.density: missing required key"));
  }
  SECTION("wrong unit") {
    const auto e = card_error("unit.yaml", replace(good_card, "2.5 g/cm^3", "2.5 furlongs"));
    CHECK_THAT(e, Catch::Contains(":3: grains.density: unknown unit 'furlongs' (expected kg/m^3, g/cm^3)"));
  }
  SECTION("negative value") {
    const auto e = card_error("negative.yaml", replace(good_card, "2.5 g/cm^3", "-2.5 g/cm^3"));
    CHECK_THAT(e, Catch::Contains("grains.density: must be positive"));
  }
  SECTION("not a number") {
    const auto e = card_error("nan.yaml", replace(good_card, "friction: 0.4", "friction: nan"));
    CHECK_THAT(e, Catch::Contains("grains.friction: expected a finite number, got 'nan'"));
  }
  SECTION("fractions that do not add up") {
    const auto e = card_error("fractions.yaml", replace(good_card, "fraction: 0.5}\n      - {diameter: 1 mm",
                                                        "fraction: 0.7}\n      - {diameter: 1 mm"));
    CHECK_THAT(e, Catch::Contains("classes: fractions must add up to 1"));
  }
  SECTION("syntax error") {
    const auto e = card_error("syntax.yaml", "name: [unclosed\n");
    CHECK_THAT(e, Catch::Contains("YAML syntax error"));
  }
  SECTION("missing file") {
    CHECK_THROWS_WITH(load_material_card("/nonexistent/card.yaml"),
                      Catch::Contains("/nonexistent/card.yaml: no such file"));
  }
}

TEST_CASE("a card is read from a regular file of bounded size, once", "[materials][hostile]") {
  SECTION("a device would grow without end") {
    CHECK_THROWS_WITH(load_material_card("/dev/zero"), Catch::Contains("/dev/zero: not a regular file"));
  }
  SECTION("a FIFO would block") {
    const auto fifo = std::filesystem::temp_directory_path() / "pendular-test-card.fifo";
    std::filesystem::remove(fifo);
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    CHECK_THROWS_WITH(load_material_card(fifo), Catch::Contains("not a regular file"));
    std::filesystem::remove(fifo);
  }
  SECTION("a loop of symbolic links") {
    const auto a = std::filesystem::temp_directory_path() / "pendular-test-loop-a.yaml";
    const auto b = std::filesystem::temp_directory_path() / "pendular-test-loop-b.yaml";
    std::filesystem::remove(a), std::filesystem::remove(b);
    std::filesystem::create_symlink(b, a), std::filesystem::create_symlink(a, b);
    CHECK_THROWS_WITH(load_material_card(a), Catch::Contains("a loop of symbolic links"));
    std::filesystem::remove(a), std::filesystem::remove(b);
  }
  SECTION("one byte over the limit is refused, the limit itself loads") {
    std::string text = std::string(good_card) + "# ";
    const std::string at_limit = text + std::string(config::largest_input - text.size() - 1, 'x') + "\n";
    REQUIRE(at_limit.size() == config::largest_input);
    CHECK_NOTHROW(load_material_card(write_temp("at-limit.yaml", at_limit)));
    CHECK_THROWS_WITH(load_material_card(write_temp("over-limit.yaml", at_limit + "#")),
                      Catch::Contains("more than 32768 bytes"));
  }
  SECTION("the text recorded is the text parsed, not the file as it is later") {
    const auto path = write_temp("recorded.yaml", good_card);
    const MaterialCard card = load_material_card(path);
    std::ofstream(path) << replace(good_card, "friction: 0.4", "friction: 0.9");
    CHECK(card.text == good_card);
    CHECK(card.grain_friction == 0.4);
  }
}

TEST_CASE("YAML whose shape would recurse, explode or drop a key is refused before it is built",
          "[materials][hostile]") {
  const auto error = [](const std::string& text) {
    try {
      config::Section::load_string(text, "t.yaml");
    } catch (const config::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("a: &a [*a]\n"), Catch::Contains("t.yaml:1: an alias ('*') inside the node it refers to"));
  CHECK_THAT(error("a: &a {b: *a}\n"), Catch::Contains("inside the node it refers to"));
  std::ostringstream bomb;  // 10^6 values once expanded
  bomb << "l0: &l0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k <= 5; ++k) {
    bomb << "l" << k << ": &l" << k << " [*l" << k - 1;
    for (int j = 1; j < 10; ++j) bomb << ", *l" << k - 1;
    bomb << "]\n";
  }
  CHECK_THAT(error(bomb.str()), Catch::Contains("more than 100000 values once its aliases"));
  CHECK_THAT(error(std::string(70, '[') + std::string(70, ']') + "\n"), Catch::Contains("nested more than 64 levels"));
  CHECK_THAT(error("a: 1\nb: {c: 2, c: 3}\n"),
             Catch::Contains("t.yaml:2: the key 'c' appears twice in one mapping (first on line 2)"));
  CHECK_THAT(error("a: 1\n---\nb: 2\n"), Catch::Contains("a second YAML document"));
  // What stays allowed: an alias to a finished node, the same key in two mappings, a scalar equal to a key.
  CHECK(error("a: &x {k: 1}\nb: *x\nc: {k: 2}\nd: k\n") == "no error");
  CHECK_THAT(error(std::string(60, '[') + std::string(60, ']') + "\n"),
             Catch::Contains("expected a mapping"));  // 60 deep passes the bound
}
