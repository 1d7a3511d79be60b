#include "report/document.hpp"

#include <cctype>
#include <fstream>
#include <iterator>
#include <sstream>

namespace pendular::report {

namespace fs = std::filesystem;

namespace {

std::string read_binary(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t k = 0;
  for (; k + 2 < bytes.size(); k += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8) |
                       static_cast<unsigned char>(bytes[k + 2]);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], table[v & 63]};
  }
  if (k + 1 == bytes.size()) {
    const unsigned v = static_cast<unsigned char>(bytes[k]) << 16;
    out += {table[v >> 18], table[(v >> 12) & 63], '=', '='};
  } else if (k + 2 == bytes.size()) {
    const unsigned v = (static_cast<unsigned char>(bytes[k]) << 16) | (static_cast<unsigned char>(bytes[k + 1]) << 8);
    out += {table[v >> 18], table[(v >> 12) & 63], table[(v >> 6) & 63], '='};
  }
  return out;
}

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : c == '\'' ? "&#39;" : std::string(1, c);
  return out;
}

// A cell's text must not end its column early.
std::string escape_cell(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '|' ? "\\|" : c == '\n' ? " " : std::string(1, c);
  return out;
}

const char* colour_of(Shade shade) {
  switch (shade) {
    case Shade::pass:
      return "#c8f0c8";
    case Shade::fail:
      return "#f5c0c0";
    case Shade::neutral:
      return "#e8e8e8";
    case Shade::marked:
      return "#fff3c0";
    case Shade::none:
      break;
  }
  return nullptr;
}

std::string style_of(Shade shade) {
  const char* colour = colour_of(shade);
  return colour ? std::string(" style='background:") + colour + "'" : std::string();
}

std::string heading_tag(int level) {
  std::string tag = "h";
  tag += std::to_string(level);
  return tag;
}

std::string data_image(const fs::path& png) { return "data:image/png;base64," + base64(read_binary(png)); }

// --- Markdown -------------------------------------------------------------------------------------

std::string markdown_spans(const Spans& spans) {
  std::string out;
  for (const Span& s : spans) {
    std::string text = s.style == Span::Style::strong ? "**" + s.text + "**"
                       : s.style == Span::Style::code ? "`" + s.text + "`"
                                                      : s.text;
    out += s.href.empty() ? text : "[" + text + "](" + s.href + ")";
  }
  return out;
}

struct MarkdownBlock {
  std::ostringstream& md;
  int level;
  void operator()(const Paragraph& p) const { md << markdown_spans(p.spans) << "\n\n"; }
  void operator()(const List& l) const {
    for (const Spans& item : l.items) md << "- " << markdown_spans(item) << "\n";
    md << "\n";
  }
  void operator()(const Table& t) const {
    md << "|";
    for (const auto& h : t.header) md << " " << escape_cell(h) << " |";
    md << "\n|";
    for (std::size_t k = 0; k < t.header.size(); ++k) md << " --- |";
    md << "\n";
    for (const auto& row : t.rows) {
      md << "|";
      for (const Cell& c : row.cells) {
        md << " ";
        if (c.anchor.empty())
          md << escape_cell(c.text);
        else
          md << "[" << escape_cell(c.text) << "](#" << c.anchor << ")";
        md << " |";
      }
      md << "\n";
    }
    md << "\n";
  }
  void operator()(const Figure& f) const {
    md << std::string(std::size_t(level + 1), '#') << " " << f.label << "\n\n";
    if (!f.drawn()) {
      md << "Not drawn: " << f.missing << "\n\n";
      return;
    }
    md << "![" << f.label << "](" << f.png.filename().string() << ")\n\n" << f.caption << " Data:";
    for (const auto& d : f.data) md << " [" << d.filename().string() << "](" << d.filename().string() << ")";
    if (f.has_svg) md << " (SVG: [" << f.png.stem().string() << ".svg](" << f.png.stem().string() << ".svg))";
    md << "\n\n";
  }
};

// --- HTML -----------------------------------------------------------------------------------------

std::string html_spans(const Spans& spans) {
  std::string out;
  for (const Span& s : spans) {
    std::string text = escape_html(s.text);
    if (s.style == Span::Style::strong) text = "<b>" + text + "</b>";
    if (s.style == Span::Style::code) text = "<code>" + text + "</code>";
    out += s.href.empty() ? text : "<a href='" + escape_html(s.href) + "'>" + text + "</a>";
  }
  return out;
}

struct HtmlBlock {
  std::ostringstream& html;
  int level;
  void operator()(const Paragraph& p) const {
    html << "<p" << style_of(p.shade) << ">" << html_spans(p.spans) << "</p>";
  }
  void operator()(const List& l) const {
    html << "<ul>";
    for (const Spans& item : l.items) html << "<li>" << html_spans(item) << "</li>";
    html << "</ul>";
  }
  void operator()(const Table& t) const {
    html << "<table><tr>";
    for (const auto& h : t.header) html << "<th>" << escape_html(h) << "</th>";
    html << "</tr>";
    for (const auto& row : t.rows) {
      html << "<tr" << style_of(row.shade) << ">";
      for (const Cell& c : row.cells) {
        html << "<td" << style_of(c.shade) << ">";
        if (c.anchor.empty())
          html << escape_html(c.text);
        else if (c.thumbnail.empty())
          html << "<a href='#" << c.anchor << "'>" << escape_html(c.text) << "</a>";
        else
          html << "<a href='#" << c.anchor << "'><img alt='" << escape_html(c.text) << " (thumbnail)' width='160' src='"
               << data_image(c.thumbnail) << "'></a>";
        html << "</td>";
      }
      html << "</tr>";
    }
    html << "</table>";
  }
  void operator()(const Figure& f) const {
    const std::string tag = heading_tag(level + 1);
    html << "<" << tag << " id='" << anchor_of(f.label) << "'>" << escape_html(f.label) << "</" << tag << ">";
    if (!f.drawn()) {
      html << "<p>Not drawn: " << escape_html(f.missing) << "</p>";
      return;
    }
    html << "<img alt='" << escape_html(f.label) << "' src='" << data_image(f.png) << "'><p>" << escape_html(f.caption)
         << " Data:";
    for (const auto& d : f.data)
      html << " <a href='" << escape_html(d.filename().string()) << "'>" << escape_html(d.filename().string())
           << "</a>";
    html << "</p>";
  }
};

}  // namespace

Figure missing_figure(std::string label, std::string why) {
  Figure f;
  f.label = std::move(label);
  f.missing = why.empty() ? std::string("no reason was given") : std::move(why);
  f.has_svg = false;
  return f;
}

std::string anchor_of(const std::string& label) {
  std::string out;
  for (const char c : label) {
    if (std::isalnum(static_cast<unsigned char>(c)))
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-')
      out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string to_markdown(const Document& document) {
  std::ostringstream md;
  md << "# " << document.title << "\n\n";
  for (const Section& s : document.sections) {
    if (!s.title.empty()) md << std::string(std::size_t(s.level), '#') << " " << s.title << "\n\n";
    for (const Block& b : s.blocks) std::visit(MarkdownBlock{md, s.level}, b);
  }
  return md.str();
}

std::string to_html(const Document& document) {
  std::ostringstream html;
  html << "<!DOCTYPE html><html><head><meta charset='utf-8'><title>" << escape_html(document.title)
       << "</title><style>body{font-family:sans-serif;max-width:1100px;margin:2em auto;line-height:1.4}"
          "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #999;padding:3px 8px;font-size:90%}"
          "img{max-width:100%;border:1px solid #ccc}</style></head><body>";
  html << "<h1>" << escape_html(document.title) << "</h1>";
  for (const Section& s : document.sections) {
    if (!s.title.empty()) {
      const std::string tag = heading_tag(s.level);
      html << "<" << tag;
      if (!s.anchor.empty()) html << " id='" << s.anchor << "'";
      html << ">" << escape_html(s.title) << "</" << tag << ">";
    }
    for (const Block& b : s.blocks) std::visit(HtmlBlock{html, s.level}, b);
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace pendular::report
