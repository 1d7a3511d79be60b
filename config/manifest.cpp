#include "config/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "config/config.hpp"
#include "engine/contact/model.hpp"
#include "engine/scenes/placement.hpp"

namespace pendular {

using config::ConfigError;
using config::Quantity;
using config::Section;

double estimated_grains(const Manifest& m) {
  const PreparationSpec& prep = m.preparation;
  if (prep.grains > 0) return double(prep.grains);
  const double area = std::numbers::pi * 0.25 * prep.geometry.diameter * prep.geometry.diameter;
  return prep.target_solid_fraction * area * (prep.geometry.lower_height + prep.geometry.upper_sample_height) /
         m.material.sizes.mean_grain_volume();
}

namespace {

// Deep merge in place: mappings merge key by key, anything else is replaced by the override. Done on
// the loaded nodes (no clone), so keys and values keep their line numbers for error messages.
void merge_into(YAML::Node base, const YAML::Node& overrides) {
  for (const auto& entry : overrides) {
    if (!entry.first.IsScalar()) continue;  // not a key of ours: the section's finish() reports it
    const std::string key = entry.first.Scalar();
    const YAML::Node& view = base;
    if (view[key] && view[key].IsMap() && entry.second.IsMap())
      merge_into(base[key], entry.second);
    else
      base[key] = entry.second;
  }
}

std::string format_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// A number as a case id writes it (six significant digits): two sweep values that print the same
// would share one case file, so the loader refuses them.
std::string id_number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Refuses a sweep list in which two values are equal or print the same in a case id.
void refuse_colliding_values(const Section& sweep, const std::string& key, const std::vector<double>& values) {
  const YAML::Node written = sweep.node()[key];
  const auto as_written = [&](std::size_t k) {
    return written.IsSequence() && k < written.size() ? written[k].Scalar() : id_number(values[k]);
  };
  for (std::size_t a = 0; a < values.size(); ++a)
    for (std::size_t b = a + 1; b < values.size(); ++b)
      if (id_number(values[a]) == id_number(values[b]))
        sweep.fail(key, "the values '" + as_written(a) + "' and '" + as_written(b) + "' " +
                            (values[a] == values[b] ? "are equal"
                                                    : "both print as " + id_number(values[a]) + " in a case id") +
                            ": they would run as one case, in one file; give each value once");
}

std::vector<std::string> split_key(const std::string& dotted) {
  std::vector<std::string> parts;
  std::size_t from = 0;
  for (std::size_t dot; (dot = dotted.find('.', from)) != std::string::npos; from = dot + 1)
    parts.push_back(dotted.substr(from, dot - from));
  parts.push_back(dotted.substr(from));
  return parts;
}

// Whether every section on the way to a dotted key exists as a mapping (the key itself may be an
// optional one the base leaves out).
bool has_parent(const YAML::Node& root, const std::vector<std::string>& parts, std::size_t k = 0) {
  if (k + 1 == parts.size()) return root.IsMap();
  const YAML::Node child = root[parts[k]];
  return child && child.IsMap() && has_parent(child, parts, k + 1);
}

void set_key(YAML::Node node, const std::vector<std::string>& parts, const std::string& value, std::size_t k = 0) {
  if (k + 1 == parts.size()) {
    node[parts[k]] = value;
    return;
  }
  set_key(node[parts[k]], parts, value, k + 1);
}

// The YAML of one study scene: the base with knobs' values (and the keys set with them) in place.
std::string scene_yaml(const Manifest& study, const std::vector<std::pair<std::size_t, std::size_t>>& knob_values) {
  YAML::Node root = YAML::Load(study.study_base_yaml);
  // Keys set along with a knob first, the knobs' own keys last: in the chosen combination a knob's
  // choice wins over what another knob carries along (the stiffness knob's time steps at its base value).
  for (const auto& [knob, value] : knob_values)
    for (const auto& [key, values] : study.study.knobs[knob].with) set_key(root, split_key(key), values[value]);
  for (const auto& [knob, value] : knob_values)
    set_key(root, split_key(study.study.knobs[knob].key), study.study.knobs[knob].values[value]);
  return YAML::Dump(root);
}
std::string scene_yaml(const Manifest& study, std::size_t knob, std::size_t value) {
  return scene_yaml(study, {{knob, value}});
}

// Each knob with a chosen value, at that value.
std::vector<std::pair<std::size_t, std::size_t>> chosen_values(const Manifest& study) {
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (std::size_t k = 0; k < study.study.knobs.size(); ++k) {
    const StudyKnob& knob = study.study.knobs[k];
    const auto it = std::find(knob.values.begin(), knob.values.end(), knob.chosen);
    if (!knob.chosen.empty() && it != knob.values.end())
      out.emplace_back(k, static_cast<std::size_t>(it - knob.values.begin()));
  }
  return out;
}

std::string slug_of(const std::string& key, const std::string& value) {
  std::string slug = split_key(key).back() + "-";
  for (const char c : value)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_')
      slug += c;
    else if (c == '/')
      slug += '_';
  return slug;
}

// `known`: a card already read (a study's own), used instead of reading its file again.
Manifest load_resolved(YAML::Node root, const std::filesystem::path& file, const std::string& profile,
                       const MaterialCard* known = nullptr);

// What one manifest may ask of the machine, so that a typo (a time step of 1e-30 s, a distance of
// 1e300 m, a cell of a metre) is refused at load with its estimate instead of running for ever or
// exhausting memory. The paper profile needs about 17,000 grains, at most 2.5 million preparation
// steps and 450,000 shear steps per case, 2,500 records: these limits are 100 times that or more.
constexpr double most_grains = 2e6;   // about 2 GB of particles, neighbour lists and histories
constexpr double most_steps = 5e8;    // per preparation and per shear: days for the paper's cell
constexpr double most_records = 1e6;  // rows of a case's series
constexpr std::size_t most_snapshots = 1000;

}  // namespace

std::string case_inputs(const std::string& resolved_yaml) {
  YAML::Node root = YAML::Load(resolved_yaml);
  if (!root.IsMap()) return YAML::Dump(root);  // not a manifest: nothing to strip, and it matches no manifest
  for (const char* key : {"paper", "description", "checks", "material"}) root.remove(key);
  const YAML::Node& view = root;  // a const lookup: a missing key stays missing
  if (view["sweep"] && view["sweep"].IsMap()) {
    YAML::Node sweep = root["sweep"];
    sweep.remove("confining_stress");
    sweep.remove("water_content");
    if (sweep.size() == 0) root.remove("sweep");
  }
  return YAML::Dump(root);
}

Manifest load_manifest(const std::filesystem::path& file, const std::string& profile) {
  YAML::Node root = Section::load_file(file).node();
  if (root["profiles"]) {
    Section profiles(root["profiles"], file.string(), "profiles");
    if (!profiles.has(profile)) profiles.fail(profile, "no such profile in this manifest (expected quick or paper)");
    // An empty profile changes nothing; anything but a mapping would be ignored, so every profile
    // (not only the one that runs) must be one.
    for (const auto& entry : root["profiles"])
      if (!entry.second.IsNull() && !entry.second.IsMap())
        profiles.fail(entry.first.Scalar(), "a profile is a mapping of the keys it changes (or empty), got a " +
                                                std::string(entry.second.IsSequence() ? "list" : "single value"));
    const YAML::Node overrides = root["profiles"][profile];
    if (overrides.IsMap()) merge_into(root, overrides);
    root.remove("profiles");
  } else {  // a user's manifest as written: the same values whatever the profile (the caller says so)
    Manifest m = load_resolved(root, file, profile);
    m.defines_profiles = false;
    return m;
  }
  return load_resolved(root, file, profile);
}

namespace {

// A manifest with its profile merged in: every section read and checked.
Manifest load_resolved(YAML::Node root, const std::filesystem::path& file, const std::string& profile,
                       const MaterialCard* known) {
  Manifest m;
  m.file = file.string();
  m.profile = profile;
  m.resolved_yaml = YAML::Dump(root);
  m.case_inputs_yaml = case_inputs(m.resolved_yaml);
  Section s(root, m.file, "");

  m.experiment = s.text("experiment");
  // The name is the experiment's directory under --out: a plain name, never a path (`../x`, `/tmp/x`)
  // nor a directory the results store keeps for itself.
  s.require(
      config::is_plain_name(m.experiment), "experiment",
      "must be a plain name of at most 100 letters, digits, '-', '_' or '.' (not starting with '.'): it names the "
      "experiment's directory under the results directory");
  s.require(m.experiment != "samples" && m.experiment != "report", "experiment",
            "'" + m.experiment + "' is a directory the results store keeps for itself (samples/, report/)");
  m.paper = s.text("paper");
  m.description = s.text_or("description", "");
  const std::string kind = s.choice_or(
      "kind", {"shear", "capillary-law", "bond-attribution", "analysis", "stability", "speed-accuracy"}, "shear");
  m.kind = kind == "shear"              ? ManifestKind::shear
           : kind == "capillary-law"    ? ManifestKind::capillary_law
           : kind == "bond-attribution" ? ManifestKind::bond_attribution
           : kind == "analysis"         ? ManifestKind::analysis
           : kind == "stability"        ? ManifestKind::stability
                                        : ManifestKind::speed_accuracy;
  const std::filesystem::path card = file.parent_path() / s.text("material");
  if (!std::filesystem::exists(card)) s.fail("material", "no material card at " + card.string());
  if (std::filesystem::is_directory(card))
    s.fail("material", "expected a material card file, got the directory " + card.string());
  // Read once: a study's scenes run with the card its load read, even if the file changes meanwhile.
  m.material = known && known->file == card.string() ? *known : load_material_card(card);
  if (s.has("checks")) m.checks = s.strings("checks");

  if (m.kind == ManifestKind::analysis) {
    Section a = s.section("analysis");
    m.analysis.of = a.text("of");
    if (auto c = a.optional_section("case")) {
      m.analysis.water_content = c->number("water_content");
      c->require(m.analysis.water_content >= 0.0 && m.analysis.water_content < 0.05, "water_content",
                 "must lie in the pendular range 0 <= w < 0.05");
      m.analysis.confining_stress = c->number("confining_stress", Quantity::stress);
      c->require(m.analysis.confining_stress > 0.0, "confining_stress", "must be positive");
      c->finish();
    }
    m.analysis.slab_diameters = a.number_or("slab", 2.0);
    a.require(m.analysis.slab_diameters > 0.0, "slab", "must be positive (mean diameters)");
    m.analysis.weak_fraction = a.number_or("weak_fraction", 1.0);
    a.require(m.analysis.weak_fraction >= 0.0, "weak_fraction", "must not be negative");
    if (auto y = a.optional_section("young_laplace")) {
      // Each value a solve of seconds: a grid is bounded so that a typo cannot ask for days.
      const auto grid = [&](const char* key, std::vector<double>& out, Quantity quantity, double lo, double hi,
                            const char* range) {
        out = y->numbers(key, quantity);
        y->require(!out.empty() && out.size() <= 12, key, "expected 1 to 12 values");
        for (const double v : out) y->require(v >= lo && v <= hi, key, std::string("every value must lie in ") + range);
      };
      grid("radius_ratios", m.analysis.radius_ratios, Quantity::dimensionless, 1.0, 10.0,
           "[1, 10] (R2 / R1, R2 the larger)");
      grid("volumes", m.analysis.volumes, Quantity::dimensionless, 1e-6, 0.2,
           "[1e-6, 0.2] (V / R2^3: a pendular bridge)");
      grid("contact_angles", m.analysis.contact_angles, Quantity::angle, 0.0, 50.0 * 3.14159265358979323846 / 180,
           "[0, 50 deg]");
      grid("gap_fractions", m.analysis.gap_fractions, Quantity::dimensionless, 0.0, 0.99,
           "[0, 0.99] (of the rupture distance)");
      y->finish();
    }
    a.finish();
    s.finish();
    return m;
  }

  if (m.kind == ManifestKind::capillary_law) {
    Section c = s.section("capillary");
    const auto radii = c.numbers("radii", Quantity::length);
    c.require(radii.size() == 2 && radii[0] > 0.0 && radii[1] > 0.0, "radii", "expected two positive radii");
    m.capillary.radius_1 = radii[0];
    m.capillary.radius_2 = radii[1];
    m.capillary.volumes = c.numbers("volumes", Quantity::volume);
    for (double v : m.capillary.volumes) c.require(v > 0.0, "volumes", "every volume must be positive");
    Section gaps = c.section("gaps");
    m.capillary.gap_from = gaps.number("from", Quantity::length);
    m.capillary.gap_to = gaps.number("to", Quantity::length);
    const long count = gaps.integer("count");
    gaps.require(count >= 2 && count <= 100000, "count", "must lie in 2 .. 100000");
    gaps.require(m.capillary.gap_to > m.capillary.gap_from, "to", "must exceed from");
    m.capillary.gap_count = static_cast<std::size_t>(count);
    gaps.finish();
    c.finish();
    s.finish();
    return m;
  }

  PreparationSpec& prep = m.preparation;
  prep.material.sizes = m.material.sizes;
  prep.material.density = m.material.grain_density;
  prep.material.liquid = m.material.liquid;
  prep.material.grain_law.friction = m.material.grain_friction;

  Section geometry = s.section("geometry");
  prep.geometry.diameter = geometry.number("diameter", Quantity::length);
  prep.geometry.lower_height = geometry.number("lower_height", Quantity::length);
  prep.geometry.upper_sample_height = geometry.number("upper_sample_height", Quantity::length);
  prep.geometry.upper_ring_height = geometry.number("upper_ring_height", Quantity::length);
  const double largest =
      m.material.sizes.classes.empty()
          ? 0.0
          : std::max_element(m.material.sizes.classes.begin(), m.material.sizes.classes.end(), [](auto a, auto b) {
              return a.diameter < b.diameter;
            })->diameter;
  geometry.require(prep.geometry.diameter > 4.0 * largest, "diameter",
                   "must exceed four of the largest grains (" + format_number(largest) + " m)");
  geometry.require(prep.geometry.lower_height > 0.0, "lower_height", "must be positive");
  geometry.require(prep.geometry.upper_sample_height > 0.0, "upper_sample_height", "must be positive");
  geometry.require(prep.geometry.upper_ring_height > prep.geometry.upper_sample_height, "upper_ring_height",
                   "must exceed upper_sample_height");
  geometry.finish();

  Section contact = s.section("contact");
  ContactLawParameters& law = prep.material.grain_law;
  const std::string tangential = contact.text_or("tangential", std::string(keyword_of(law.tangential)));
  const auto named = tangential_law_named(tangential);
  std::string choices;
  for (const auto& entry : tangential_laws) choices += (choices.empty() ? "" : ", ") + std::string(entry.keyword);
  contact.require(named.has_value(), "tangential",
                  "unknown tangential law '" + tangential + "' (one of: " + choices + ")");
  law.tangential = *named;
  for (const auto& field : contact_parameter_fields) {  // every parameter from its one description
    if (field.source == ParameterSource::card) continue;
    const std::string key(field.key);
    const Quantity quantity = field.unit == "N/m" ? Quantity::stiffness : Quantity::dimensionless;
    double& value = law.*field.member;
    value = field.source == ParameterSource::manifest_required ? contact.number(key, quantity)
                                                               : contact.number_or(key, value, quantity);
    const bool above = field.lower_open ? value > field.lower : value >= field.lower;
    const std::string lower = format_number(field.lower);
    const std::string range =
        std::isinf(field.upper)
            ? (field.lower_open ? (field.lower == 0.0 ? "be positive" : "exceed " + lower) : "be >= " + lower)
            : "lie in " + std::string(field.lower_open ? "(" : "[") + lower + ", " + format_number(field.upper) + "]";
    contact.require(above && value <= field.upper, key, "must " + range);
  }
  prep.material.wall_friction = contact.number("wall_friction");
  contact.require(prep.material.wall_friction >= 0.0, "wall_friction", "must be >= 0");
  contact.finish();

  // dt against the guide of docs/physics.md for the smallest pair of the card.
  double smallest = largest;
  for (const auto& c : m.material.sizes.classes) smallest = std::min(smallest, c.diameter);
  const double smallest_mass = m.material.grain_density * std::numbers::pi / 6.0 * smallest * smallest * smallest;
  const double guide = critical_time_step_guide(0.5 * smallest_mass, prep.material.grain_law.normal_stiffness);
  m.time_step_guide = guide;

  Section preparation = s.section("preparation");
  prep.seed = static_cast<std::uint64_t>(preparation.integer("seed"));
  prep.consolidation_stress = preparation.number("consolidation_stress", Quantity::stress);
  preparation.require(prep.consolidation_stress > 0.0, "consolidation_stress", "must be positive");
  prep.target_solid_fraction = preparation.number_or("target_solid_fraction", 0.6);
  preparation.require(prep.target_solid_fraction > 0.3 && prep.target_solid_fraction < 0.74, "target_solid_fraction",
                      "must lie in (0.3, 0.74)");
  prep.time_step = preparation.number("time_step", Quantity::time);
  preparation.require(prep.time_step > 0.0 && prep.time_step <= guide, "time_step",
                      "must be positive and at most the stability guide " + format_number(guide) + " s");
  const long grains = preparation.integer_or("grains", 0);
  preparation.require(grains >= 0, "grains", "must be >= 0 (0: fill the sample height)");
  prep.grains = static_cast<std::size_t>(grains);
  prep.max_consolidation_time = preparation.number_or("max_consolidation_time", 0.5, Quantity::time);
  preparation.require(prep.max_consolidation_time > 0.0, "max_consolidation_time", "must be positive");
  prep.skin_fraction = preparation.number_or("skin", prep.skin_fraction);
  preparation.require(prep.skin_fraction > 0.0 && prep.skin_fraction <= 1.0, "skin",
                      "must lie in (0, 1] (Verlet skin over the number-mean diameter)");
  prep.lid_mass = preparation.number_or("lid_mass", 0.0);
  preparation.require(prep.lid_mass >= 0.0, "lid_mass", "must be >= 0 kg (0: the grains' mass)");
  const std::string placement = preparation.choice_or("placement", {"auto", "random", "lattice"}, "auto");
  prep.placement = placement == "random"    ? PlacementMethod::random
                   : placement == "lattice" ? PlacementMethod::lattice
                                            : PlacementMethod::automatic;
  if (preparation.has("placement_solid_fraction")) {
    preparation.require(prep.placement != PlacementMethod::lattice, "placement_solid_fraction",
                        "sets the random placement's density (placement: auto or random); the lattice has its own");
    prep.placement_solid_fraction = preparation.number("placement_solid_fraction");
    preparation.require(prep.placement_solid_fraction > 0.0 && prep.placement_solid_fraction <= 0.5,
                        "placement_solid_fraction", "must lie in (0, 0.5] (a random fill of spheres jams below 0.5)");
  }
  {
    const double estimated = estimated_grains(m);
    if (!(estimated <= most_grains))
      (prep.grains > 0 ? preparation : geometry)
          .fail(prep.grains > 0 ? "grains" : "diameter",
                "the sample would hold about " + format_number(estimated) + " grains, more than the limit " +
                    format_number(most_grains) + " (the paper's cell holds about 17,000)");
    const double steps = (prep.deposition.max_time + prep.max_consolidation_time) / prep.time_step;
    if (!(steps <= most_steps))
      preparation.fail("time_step",
                       "the preparation may take up to " + format_number(steps) +
                           " steps ((deposition's 2 s + max_consolidation_time) / time_step), more than the limit " +
                           format_number(most_steps));
  }
  if (prep.placement == PlacementMethod::random) {
    // The one placement that can fail, and only by trying it (milliseconds): tried here, before any work.
    try {
      place_grains(prep);
    } catch (const NoFreeSpot& stopped) {
      const char* key = preparation.has("placement_solid_fraction") ? "placement_solid_fraction" : "placement";
      preparation.fail(key, "a random placement at a solid fraction of " +
                                format_number(prep.placement_solid_fraction) + " places " +
                                std::to_string(stopped.placed) + " of the " + std::to_string(sample_grain_count(prep)) +
                                " grains in this cell, then finds no free spot; lower "
                                "placement_solid_fraction or set placement: auto or lattice");
    }
  }
  preparation.finish();

  if (m.kind == ManifestKind::bond_attribution) {
    Section sweep = s.section("sweep");
    m.water_contents = sweep.numbers("water_content");
    for (double w : m.water_contents)
      sweep.require(w > 0.0 && w < 0.05, "water_content",
                    "every value must lie in the pendular range 0 < w < 0.05, got " + format_number(w));
    refuse_colliding_values(sweep, "water_content", m.water_contents);
    sweep.finish();
    s.finish();
    return m;
  }

  Section shear = s.section("shear");
  m.shear.velocity = shear.number("velocity", Quantity::velocity);
  shear.require(m.shear.velocity > 0.0, "velocity", "must be positive");
  m.shear.distance = shear.number("distance", Quantity::length);
  shear.require(m.shear.distance > 0.0, "distance", "must be positive");
  m.shear.time_step = shear.number("time_step", Quantity::time);
  // Beyond the guide only when forced: experiments/stability.yaml maps what larger steps do (its
  // runs stay stable to 2x the guide for this mix and fail neither method up to 3x; tau drifts past).
  const bool forced = shear.flag_or("force_time_step", false);
  shear.require(m.shear.time_step > 0.0 && (m.shear.time_step <= guide || (forced && m.shear.time_step <= 10 * guide)),
                "time_step",
                "must be positive and at most the stability guide " + format_number(guide) +
                    " s (shear.force_time_step: true allows up to 10x; see the stability map)");
  m.shear.method = shear.choice("redistribution", {"1", "2"}) == "1" ? Redistribution::global : Redistribution::local;
  // Method 1's "contact list" (docs/physics.md, "Water content and bond volumes"): every pair within its
  // de-bonding distance (the paper's attribution repeated, the default) or the contacts and the bonds.
  const bool from_contacts = shear.choice_or("bond_candidates", {"all-pairs", "contacts"}, "all-pairs") == "contacts";
  m.shear.bond_removal_fraction = shear.number_or("bond_removal_fraction", 0.0);
  shear.require(m.shear.bond_removal_fraction >= 0.0 && m.shear.bond_removal_fraction < 1.0, "bond_removal_fraction",
                "must lie in [0, 1)");
  m.shear.relax_time = shear.number_or("relax_time", 2e-3, Quantity::time);
  shear.require(m.shear.relax_time > 0.0, "relax_time", "must be positive (the load is ramped over its first half)");
  m.shear.max_relax_time = shear.number_or("max_relax_time", 0.2, Quantity::time);
  shear.require(m.shear.max_relax_time >= m.shear.relax_time, "max_relax_time", "must be at least relax_time");
  const double shear_steps = estimated_shear_steps(m.shear);
  if (!(shear_steps <= most_steps))
    shear.fail(m.shear.time_step < 1e-3 * guide                               ? "time_step"
               : m.shear.distance / m.shear.velocity > m.shear.max_relax_time ? "distance"
                                                                              : "max_relax_time",
               "the shear may take up to " + format_number(shear_steps) +
                   " steps ((distance / velocity + max_relax_time) / time_step), more than the limit " +
                   format_number(most_steps));
  m.shear.seed = prep.seed;
  shear.finish();
  if (m.kind == ManifestKind::stability) {
    Section st = s.section("stability");
    m.stability.time_step_factors = st.numbers("time_step_factors");
    st.require(m.stability.time_step_factors.size() >= 2, "time_step_factors", "expected at least two factors");
    for (double f : m.stability.time_step_factors)
      st.require(f > 0.0 && f <= 10.0, "time_step_factors", "every factor must lie in (0, 10]");
    std::sort(m.stability.time_step_factors.begin(), m.stability.time_step_factors.end());
    m.stability.tau_bound = st.number_or("tau_bound", 0.2);
    st.require(m.stability.tau_bound > 0.0, "tau_bound", "must be positive");
    m.stability.energy_bound = st.number_or("energy_bound", 10.0);
    st.require(m.stability.energy_bound > 1.0, "energy_bound", "must exceed 1");
    st.finish();
  }
  if (m.kind == ManifestKind::speed_accuracy) {
    YAML::Node base = YAML::Clone(root);
    base.remove("study");
    base.remove("kind");
    base.remove("checks");  // the study's checks read the study, not each scene
    m.study_base_yaml = YAML::Dump(base);
    Section study = s.section("study");
    std::vector<Section> knobs = study.sections("knobs");
    study.require(!knobs.empty(), "knobs", "expected at least one knob");
    for (Section& k : knobs) {
      StudyKnob knob;
      knob.name = k.text("name");
      knob.key = k.text("key");
      const auto parts = split_key(knob.key);
      k.require(parts.front() != "study" && parts.front() != "sweep" && parts.front() != "experiment", "key",
                "a knob changes the scene, not the study, its sweep or its id");
      k.require(has_parent(base, parts), "key", "no such section in the manifest for this key");
      knob.values = k.strings("values");
      k.require(knob.values.size() >= 2, "values", "expected at least two values, the first the reference");
      for (std::size_t a = 0; a < knob.values.size(); ++a)  // each value's scene has its own directory
        for (std::size_t b = a + 1; b < knob.values.size(); ++b)
          k.require(slug_of(knob.key, knob.values[a]) != slug_of(knob.key, knob.values[b]), "values",
                    "the values '" + knob.values[a] + "' and '" + knob.values[b] + "' name the same scene directory (" +
                        slug_of(knob.key, knob.values[a]) + "); give each value once");
      if (auto with = k.optional_section("with")) {
        for (const auto& entry : with->node()) {
          const std::string key = entry.first.as<std::string>();
          with->require(has_parent(base, split_key(key)), key, "no such section in the manifest for this key");
          knob.with.emplace_back(key, with->strings(key));
          with->require(knob.with.back().second.size() == knob.values.size(), key,
                        "expected one value per value of the knob (" + std::to_string(knob.values.size()) + ")");
        }
        with->finish();
      }
      knob.chosen = k.text_or("chosen", "");
      k.require(
          knob.chosen.empty() || std::find(knob.values.begin(), knob.values.end(), knob.chosen) != knob.values.end(),
          "chosen", "must be one of the knob's values");
      k.finish();
      m.study.knobs.push_back(std::move(knob));
    }
    study.finish();
    // Every scene must be a valid manifest of its own: checked now, so a bad value stops the study at
    // load with the knob that holds it.
    for (std::size_t i = 0; i < m.study.knobs.size(); ++i)
      for (std::size_t v = 0; v < m.study.knobs[i].values.size(); ++v) {
        try {
          Section scene = Section::load_string(scene_yaml(m, i, v), m.file);
          YAML::Node node = scene.node();
          load_resolved(node, file, profile, &m.material);
        } catch (const ConfigError& e) {
          knobs[i].fail("values", "the scene with " + m.study.knobs[i].key + " = " + m.study.knobs[i].values[v] +
                                      " is not a valid manifest: " + e.key() + ": " + e.message());
        }
      }
  }

  Section record = s.section("record");
  m.shear.record_interval = record.number("interval", Quantity::length);
  record.require(m.shear.record_interval > 0.0, "interval", "must be positive");
  const double records = m.shear.distance / m.shear.record_interval;
  record.require(records <= most_records, "interval",
                 "gives " + format_number(records) + " records over the shear distance, more than the limit " +
                     format_number(most_records));
  if (record.has("snapshots")) m.shear.snapshot_distances = record.numbers("snapshots", Quantity::length);
  record.require(m.shear.snapshot_distances.size() <= most_snapshots, "snapshots",
                 "at most " + std::to_string(most_snapshots) + " snapshots");
  for (double d : m.shear.snapshot_distances)
    record.require(d >= 0.0 && d <= m.shear.distance, "snapshots",
                   "every snapshot must lie within the shear distance (0 to " + format_number(m.shear.distance * 1e3) +
                       " mm), got " + format_number(d * 1e3) + " mm");
  record.finish();

  Section sweep = s.section("sweep");
  m.confining_stresses = sweep.numbers("confining_stress", Quantity::stress);
  for (double v : m.confining_stresses) sweep.require(v > 0.0, "confining_stress", "every value must be positive");
  m.water_contents = sweep.numbers("water_content");
  for (double w : m.water_contents)
    sweep.require(w >= 0.0 && w < 0.05, "water_content",
                  "every value must lie in the pendular range 0 <= w < 0.05, got " + format_number(w));
  refuse_colliding_values(sweep, "confining_stress", m.confining_stresses);
  refuse_colliding_values(sweep, "water_content", m.water_contents);
  if (sweep.has("redistribution")) {
    const auto methods = sweep.numbers("redistribution");
    for (const double v : methods) {
      sweep.require(v == 1.0 || v == 2.0, "redistribution", "every value must be 1 or 2");
      m.methods.push_back(v == 1.0 ? Redistribution::global : Redistribution::local);
    }
    refuse_colliding_values(sweep, "redistribution", methods);
  } else {
    m.methods = {m.shear.method};
  }
  if (from_contacts) {
    shear.require(std::find(m.methods.begin(), m.methods.end(), Redistribution::global) != m.methods.end(),
                  "bond_candidates", "applies to redistribution method 1 only (method 2 forms bonds at contacts)");
    if (m.shear.method == Redistribution::global) m.shear.method = Redistribution::global_from_contacts;
    for (auto& method : m.methods)
      if (method == Redistribution::global) method = Redistribution::global_from_contacts;
  }
  if (sweep.has("bond_removal_fraction")) {
    m.bond_removal_fractions = sweep.numbers("bond_removal_fraction");
    for (double f : m.bond_removal_fractions)
      sweep.require(f >= 0.0 && f < 1.0, "bond_removal_fraction", "every value must lie in [0, 1)");
    refuse_colliding_values(sweep, "bond_removal_fraction", m.bond_removal_fractions);
  } else {
    m.bond_removal_fractions = {m.shear.bond_removal_fraction};
  }
  sweep.finish();

  s.finish();
  return m;
}

}  // namespace

std::vector<ShearCase> expand_cases(const Manifest& manifest) {
  std::vector<ShearCase> cases;
  if (manifest.kind != ManifestKind::shear) return cases;  // a study's scenes expand their own
  const bool methods_swept = manifest.methods.size() > 1;
  const bool removal_swept = manifest.bond_removal_fractions.size() > 1;
  for (const double w : manifest.water_contents)
    for (const double sigma : manifest.confining_stresses)
      for (const Redistribution method : manifest.methods)
        for (const double removal : manifest.bond_removal_fractions) {
          if (w == 0.0 && removal > 0.0) continue;  // a dry sample has no bond to remove
          if (w == 0.0 && methods_swept && method != manifest.methods.front()) continue;  // nor liquid to move
          std::ostringstream id;
          id << "sigma-" << id_number(sigma) << "Pa_w-" << id_number(w);
          if (methods_swept) id << "_method-" << (reattributes_at_rebuild(method) ? 1 : 2);
          if (removal_swept) id << "_removed-" << id_number(removal);
          cases.push_back({id.str(), sigma, w, method, removal});
        }
  return cases;
}

std::vector<StudySetting> expand_study(const Manifest& study) {
  std::vector<StudySetting> settings{{"base", {}, {}}};
  std::vector<std::string> yaml{YAML::Dump(YAML::Load(study.study_base_yaml))};
  for (std::size_t k = 0; k < study.study.knobs.size(); ++k)
    for (std::size_t v = 0; v < study.study.knobs[k].values.size(); ++v) {
      const std::string scene = scene_yaml(study, k, v);
      const auto same = std::find(yaml.begin(), yaml.end(), scene);
      StudySetting* s = nullptr;
      if (same != yaml.end()) {
        s = &settings[static_cast<std::size_t>(same - yaml.begin())];
      } else {
        yaml.push_back(scene);
        s = &settings.emplace_back(
            StudySetting{slug_of(study.study.knobs[k].key, study.study.knobs[k].values[v]), {}, {}});
      }
      s->knobs.push_back(k);
      s->values.push_back(v);
    }
  const std::string chosen = scene_yaml(study, chosen_values(study));
  if (chosen != yaml.front()) {
    const auto same = std::find(yaml.begin(), yaml.end(), chosen);
    if (same != yaml.end())
      settings[static_cast<std::size_t>(same - yaml.begin())].combined = true;
    else
      settings.push_back(StudySetting{"chosen", {}, {}, true});
  }
  return settings;
}

Manifest study_setting_manifest(const Manifest& study, const StudySetting& setting) {
  const std::string yaml = !setting.knobs.empty() ? scene_yaml(study, setting.knobs.front(), setting.values.front())
                           : setting.combined     ? scene_yaml(study, chosen_values(study))
                                                  : study.study_base_yaml;
  Section scene = Section::load_string(yaml, study.file);
  Manifest m = load_resolved(scene.node(), study.file, study.profile, &study.material);
  m.experiment = study.experiment + "/" + setting.slug;
  return m;
}

std::map<std::string, AnalysisSpec> load_analysis_manifests(const std::filesystem::path& directory,
                                                            const std::string& profile) {
  std::map<std::string, AnalysisSpec> out;
  if (!std::filesystem::is_directory(directory)) return out;
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory))
    if (entry.path().extension() == ".yaml") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const auto& f : files) {
    const Manifest m = load_manifest(f, profile);
    if (m.kind == ManifestKind::analysis) out[m.experiment] = m.analysis;
  }
  return out;
}

double estimated_shear_steps(const ShearSpec& spec, bool longest_relaxation) {
  return (spec.distance / spec.velocity + (longest_relaxation ? spec.max_relax_time : spec.relax_time)) /
         spec.time_step;
}

double estimated_preparation_steps(const Manifest& m) { return 0.2 / m.preparation.time_step; }

double estimated_stability_steps(const Manifest& m, bool longest_relaxation) {
  double steps = 0.0;
  for (const double factor : m.stability.time_step_factors) {
    ShearSpec spec = m.shear;
    spec.time_step = factor * m.time_step_guide;
    steps += double(m.methods.size()) * estimated_shear_steps(spec, longest_relaxation);
  }
  return steps;
}

double estimated_work(const Manifest& m) {
  const double preparation_steps = estimated_preparation_steps(m);
  switch (m.kind) {
    case ManifestKind::capillary_law:
    case ManifestKind::analysis:
      return 0.0;
    case ManifestKind::bond_attribution:
      return estimated_grains(m) * preparation_steps;
    case ManifestKind::stability:
      return estimated_grains(m) * (preparation_steps + estimated_stability_steps(m));
    case ManifestKind::speed_accuracy: {
      double work = 0.0;
      for (const StudySetting& setting : expand_study(m)) work += estimated_work(study_setting_manifest(m, setting));
      return work;
    }
    case ManifestKind::shear:
      break;
  }
  return estimated_grains(m) * (double(m.water_contents.size()) * preparation_steps +
                                double(expand_cases(m).size()) * estimated_shear_steps(m.shear));
}

}  // namespace pendular
