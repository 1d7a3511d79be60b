#pragma once
// The report as one model: sections of paragraphs, lists, tables and figures, written once and
// turned into Markdown and HTML by two writers, so the two pages cannot drift apart.
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

namespace pendular::report {

// A run of text and how it is set; a non-empty href makes it a link (an in-page "#anchor" or a
// file beside the report).
struct Span {
  enum class Style { plain, strong, code };
  std::string text;
  Style style = Style::plain;
  std::string href = {};
};
using Spans = std::vector<Span>;
inline Span plain(std::string text) { return {std::move(text)}; }
inline Span strong(std::string text) { return {std::move(text), Span::Style::strong}; }
inline Span code(std::string text) { return {std::move(text), Span::Style::code}; }
inline Span link(std::string text, std::string href) { return {std::move(text), Span::Style::plain, std::move(href)}; }

// What a row or cell is judged: the HTML shades it, the Markdown says it in words elsewhere.
enum class Shade { none, pass, fail, neutral, marked };

struct Paragraph {
  Spans spans;
  Shade shade = Shade::none;
};

struct List {
  std::vector<Spans> items;
};

// A cell's text; a cell with an anchor links to that figure, shown in HTML by its thumbnail when
// it has one.
struct Cell {
  std::string text;
  Shade shade = Shade::none;
  std::string anchor = {};
  std::filesystem::path thumbnail = {};
};

struct Table {
  struct Row {
    std::vector<Cell> cells;
    Shade shade = Shade::none;
  };
  std::vector<std::string> header;
  std::vector<Row> rows;
  void add(std::vector<Cell> cells, Shade shade = Shade::none) { rows.push_back({std::move(cells), shade}); }
};

// A figure as the report shows it: drawn (an image with its caption and the files it was drawn
// from) or missing, with why. A missing figure keeps its place: a reader sees what is not there.
struct Figure {
  std::string label;  // as the paper names it, e.g. "Fig. 10(a)"; also the heading
  std::string caption;
  std::filesystem::path png;  // empty when missing
  std::vector<std::filesystem::path> data;
  bool has_svg = true;  // gnuplot figures; the OSMesa renders are PNG only
  std::string missing;  // why it is not drawn; empty when drawn
  bool drawn() const { return missing.empty() && !png.empty(); }
};
Figure missing_figure(std::string label, std::string why);

using Block = std::variant<Paragraph, List, Table, Figure>;

struct Section {
  std::string title;
  std::string anchor;  // the heading's id; empty: none
  std::vector<Block> blocks;
  int level = 2;
};

struct Document {
  std::string title;
  std::vector<Section> sections;
};

// The anchor of a heading, from its label ("Fig. 10(a)" -> "fig-10-a"), as GitHub derives it.
std::string anchor_of(const std::string& label);

std::string to_markdown(const Document& document);
// Self-contained: every figure's PNG is embedded.
std::string to_html(const Document& document);

}  // namespace pendular::report
