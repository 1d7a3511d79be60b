#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "report/document.hpp"
#include "report/figures.hpp"
#include "report/report.hpp"

using namespace pendular;

namespace {
const std::filesystem::path root(PENDULAR_SOURCE_DIR);

std::filesystem::path fresh_directory(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("pendular-report-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
}  // namespace

TEST_CASE("report model: both writers show every cell, figure and reason from the one model", "[report]") {
  report::Document doc{"A <title>", {}};
  report::Table table;
  table.header = {"check", "value"};
  table.add({{"a|b"}, {"1 < 2", report::Shade::pass}}, report::Shade::fail);
  table.add({{"Fig. 10(a)", report::Shade::none, report::anchor_of("Fig. 10(a)")}, {""}});
  report::Section section{"Results", "results", {}};
  section.blocks.push_back(report::Paragraph{{report::plain("see "), report::strong("this"), report::plain(" and "),
                                              report::code("key: value"), report::link("the table", "#results")}});
  section.blocks.push_back(table);
  section.blocks.push_back(report::missing_figure("Fig. 12", "no coordination case here"));
  doc.sections.push_back(section);

  const std::string md = report::to_markdown(doc), html = report::to_html(doc);
  CHECK(contains(md, "# A <title>\n"));
  CHECK(contains(md, "## Results\n"));
  CHECK(contains(md, "see **this** and `key: value`[the table](#results)"));
  CHECK(contains(md, "| a\\|b | 1 < 2 |"));  // a cell's bar does not end its column
  CHECK(contains(md, "| [Fig. 10(a)](#fig-10-a) |  |"));
  CHECK(contains(md, "### Fig. 12\n\nNot drawn: no coordination case here"));
  CHECK(contains(html, "<h1>A &lt;title&gt;</h1>"));
  CHECK(contains(html, "<h2 id='results'>Results</h2>"));
  CHECK(contains(html, "see <b>this</b> and <code>key: value</code><a href='#results'>the table</a>"));
  CHECK(contains(html, "<tr style='background:#f5c0c0'><td>a|b</td><td style='background:#c8f0c8'>1 &lt; 2</td>"));
  CHECK(contains(html, "<a href='#fig-10-a'>Fig. 10(a)</a>"));
  CHECK(contains(html, "<h3 id='fig-12'>Fig. 12</h3><p>Not drawn: no coordination case here</p>"));
}

TEST_CASE("report model: anchors are the headings' as GitHub derives them", "[report]") {
  CHECK(report::anchor_of("Fig. 10(a)") == "fig-10-a");
  CHECK(report::anchor_of("Fig. 13 (log-log)") == "fig-13-log-log");
  CHECK(report::anchor_of("Stability map") == "stability-map");
}

TEST_CASE("report figures: with no results every figure of the paper is shown missing, with why", "[report]") {
  const auto results = fresh_directory("empty");
  const auto dir = results / "report";
  std::filesystem::create_directories(dir);
  const std::vector<ExperimentAnalysis> analyses;
  const std::vector<CheckResult> checks;
  const std::map<std::string, AnalysisSpec> specs;
  const auto figures = report::paper_figures({results, dir, analyses, checks, specs});
  const auto labels = report::paper_figure_labels();
  REQUIRE(figures.size() == labels.size());
  for (std::size_t k = 0; k < labels.size(); ++k) {
    INFO(labels[k]);
    CHECK(figures[k].shown.label == labels[k]);
    CHECK_FALSE(figures[k].shown.drawn());
    CHECK_FALSE(figures[k].plot.has_value());
    CHECK(figures[k].shown.missing.size() > 20);  // a reason a reader can act on, not a flag
  }
}

TEST_CASE("report figures: Figs. 11 to 14 do not depend on the yield loci having a fit", "[report]") {
  const auto results = fresh_directory("no-fit");
  const auto dir = results / "report";
  std::filesystem::create_directories(dir);
  // One yield-loci case: no water content has two stresses, so Fig. 10 has no fit.
  ExperimentAnalysis loci;
  loci.experiment = "yield-loci";
  CaseStrength one;
  one.experiment = "yield-loci", one.id = "sigma-400Pa_w-0.02", one.water_content = 0.02, one.confining_stress = 400;
  one.file = results / "yield-loci" / "absent.h5";
  loci.cases.push_back(one);
  const std::vector<ExperimentAnalysis> analyses{loci};
  const std::vector<CheckResult> checks;
  std::map<std::string, AnalysisSpec> specs;
  AnalysisSpec network;
  network.of = "stress-strain", network.water_content = 0.01;  // names an experiment that did not run
  specs["force-network"] = network;
  const auto figures = report::paper_figures({results, dir, analyses, checks, specs});
  auto find = [&](const std::string& label) -> const report::Figure* {
    for (const auto& f : figures)
      if (f.shown.label == label) return &f.shown;
    return nullptr;
  };
  const report::Figure* fig10 = find("Fig. 10");
  REQUIRE(fig10);
  CHECK(contains(fig10->missing, "no fit"));
  for (const char* label : {"Fig. 11", "Fig. 12", "Fig. 13", "Fig. 14"}) {
    INFO(label);
    const report::Figure* f = find(label);
    REQUIRE(f);  // shown, as missing, though Fig. 10 has nothing to draw
    CHECK_FALSE(f->drawn());
  }
  CHECK(contains(find("Fig. 11")->missing, "stress-strain"));  // says which run it looked for
  CHECK(contains(find("Fig. 12")->missing, "coordination.yaml"));
}

TEST_CASE("report: an empty results directory gives a whole report whose every figure says why it is missing",
          "[report]") {
  const auto results = fresh_directory("whole");
  ReportInputs in;
  in.results = results;
  in.references = root / "validation" / "references.yaml";
  in.cards = root / "materials" / "cards";
  in.profile = "test";
  const ReportSummary summary = write_report(in);
  CHECK(summary.figures == 0);
  CHECK(summary.missing_figures == report::paper_figure_labels().size());
  const std::string md = read_text(summary.markdown), html = read_text(summary.html);
  for (const auto& label : report::paper_figure_labels()) {
    INFO(label);
    CHECK(contains(md, "### " + label + "\n\nNot drawn: "));
    CHECK(contains(html, "id='" + report::anchor_of(label) + "'>" + label + "</h3><p>Not drawn: "));
  }
  CHECK(contains(md, "| Fig. 8 | capillary force of one bridge |"));
  CHECK(contains(md, "[not drawn (why: Fig. 8)](#fig-8)"));  // the first screen links to the reason
  CHECK(contains(md, "## Table II: the cohesion model"));
}
