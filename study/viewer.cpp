#include "study/viewer.hpp"

#include "io/files.hpp"
#include "io/json_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace evonav::study {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

constexpr const char* kPageParts[] = {
#include "study/viewer_page.inc"
};

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// [text](target) at s[i] == '[': the text, the target and the index past it, or false.
bool bracket_link(const std::string& s, std::size_t i, std::string& text, std::string& target, std::size_t& end) {
  const auto close = s.find("](", i);
  if (close == std::string::npos) return false;
  const auto paren = s.find(')', close + 2);
  if (paren == std::string::npos) return false;
  text = s.substr(i + 1, close - i - 1);
  target = s.substr(close + 2, paren - close - 2);
  end = paren + 1;
  return true;
}

std::string inline_html(const std::string& s) {
  std::string out;
  std::size_t i = 0;
  while (i < s.size()) {
    const char c = s[i];
    std::string text, target;
    std::size_t end = 0;
    if (c == '`') {
      const auto j = s.find('`', i + 1);
      if (j != std::string::npos) {
        out += "<code>" + escape(s.substr(i + 1, j - i - 1)) + "</code>";
        i = j + 1;
        continue;
      }
    } else if (c == '!' && i + 1 < s.size() && s[i + 1] == '[' && bracket_link(s, i + 1, text, target, end)) {
      out += fmt::format("<img src=\"{}\" alt=\"{}\" loading=\"lazy\">", escape(target), escape(text));
      i = end;
      continue;
    } else if (c == '[' && bracket_link(s, i, text, target, end)) {
      out += fmt::format("<a href=\"{}\">{}</a>", escape(target), inline_html(text));
      i = end;
      continue;
    } else if (c == '*' && s.compare(i, 2, "**") == 0) {
      const auto j = s.find("**", i + 2);
      if (j != std::string::npos) {
        out += "<strong>" + inline_html(s.substr(i + 2, j - i - 2)) + "</strong>";
        i = j + 2;
        continue;
      }
    } else if (c == '*' && i + 1 < s.size() && s[i + 1] != ' ') {
      const auto j = s.find('*', i + 1);
      if (j != std::string::npos && s[j - 1] != ' ') {
        out += "<em>" + inline_html(s.substr(i + 1, j - i - 1)) + "</em>";
        i = j + 1;
        continue;
      }
    }
    out += escape(std::string(1, c));
    ++i;
  }
  return out;
}

// The cells of a pipe-table row (pipes inside code spans are kept).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  std::string cur;
  bool code = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '`') code = !code;
    if (c == '|' && !code) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  if (!out.empty() && out.front().find_first_not_of(' ') == std::string::npos) out.erase(out.begin());
  if (!out.empty() && out.back().find_first_not_of(' ') == std::string::npos) out.pop_back();
  for (auto& x : out) {
    const auto a = x.find_first_not_of(' '), b = x.find_last_not_of(' ');
    x = a == std::string::npos ? "" : x.substr(a, b - a + 1);
  }
  return out;
}

bool is_separator(const std::string& line) {
  return line.find_first_not_of("|-: ") == std::string::npos && line.find('-') != std::string::npos;
}

std::string table_html(const std::vector<std::string>& lines) {
  std::string out = "<table>\n<thead><tr>";
  for (const auto& c : cells(lines[0])) out += "<th>" + inline_html(c) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (std::size_t i = 2; i < lines.size(); ++i) {
    out += "<tr>";
    for (const auto& c : cells(lines[i])) out += "<td>" + inline_html(c) + "</td>";
    out += "</tr>\n";
  }
  return out + "</tbody>\n</table>\n";
}

std::string paragraph_html(const std::string& text) {
  // A paragraph that is one image is a figure, its alt text the caption.
  std::string alt, src;
  std::size_t end = 0;
  if (text.size() > 2 && text[0] == '!' && text[1] == '[' && bracket_link(text, 1, alt, src, end) &&
      end == text.size()) {
    return fmt::format("<figure><img src=\"{}\" alt=\"{}\" loading=\"lazy\"><figcaption>{}</figcaption></figure>\n",
                       escape(src), escape(alt), inline_html(alt));
  }
  return "<p>" + inline_html(text) + "</p>\n";
}

bool starts_with(const std::string& s, const std::string& p) { return s.compare(0, p.size(), p) == 0; }

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n =
        (bytes[i] << 16) | (i + 1 < bytes.size() ? bytes[i + 1] << 8 : 0) | (i + 2 < bytes.size() ? bytes[i + 2] : 0);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? k[n & 63] : '=';
  }
  return out;
}

void put_f32(std::vector<std::uint8_t>& out, double v) {
  const float f = static_cast<float>(v);
  std::uint32_t u = 0;
  std::memcpy(&u, &f, 4);
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<std::uint8_t>(u >> (8 * b)));  // little-endian
}

json episode_json(const ViewerEpisode& e) {
  const auto& t = e.episode.trajectory;
  std::vector<std::uint8_t> bytes;
  bytes.reserve(t.size() * 46);
  json touches = json::array();
  for (const auto& s : t) {
    for (double v : {s.pose.x, s.pose.y, s.pose.heading, s.wheel_left, s.wheel_right, s.f1_term, s.f2_term}) {
      put_f32(bytes, v);
    }
    bytes.push_back(static_cast<std::uint8_t>(static_cast<std::int8_t>(std::clamp(s.controller_class, -1, 127))));
    bytes.push_back(static_cast<std::uint8_t>((s.collided ? 1 : 0) | (s.reappeared ? 2 : 0)));
    for (double v : s.inputs) bytes.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255)));
    for (int k : s.touched) touches.push_back({s.step, k});
  }
  json places = json::array();
  for (const auto& p : e.robot.places) places.push_back({p.phi_deg, p.psi_deg});
  return {{"group", e.group},
          {"label", e.label},
          {"maze", e.maze},
          {"figure", e.figure},
          {"robot",
           {{"radius", e.robot.radius},
            {"places", places},
            {"ir_range", e.robot.ir_range},
            {"target_range", e.robot.target_range},
            {"target_span", e.robot.target_span_deg},
            {"max_wheel", e.robot.max_wheel}}},
          {"max_steps", e.max_steps},
          {"f1", e.episode.f1},
          {"f2", e.episode.f2},
          {"steps", e.episode.steps},
          {"end", engine::to_string(e.episode.end)},
          {"n", t.size()},
          {"touches", touches},
          {"data", base64(bytes)}};
}

json maze_json(const mazes::Maze& m) {
  json segments = json::array(), boxes = json::array(), circles = json::array(), targets = json::array();
  for (const auto& s : m.all_segments()) segments.push_back({s.a.x, s.a.y, s.b.x, s.b.y});
  for (const auto& b : m.boxes) boxes.push_back({b.lo.x, b.lo.y, b.hi.x, b.hi.y});
  for (const auto& c : m.circles) circles.push_back({c.centre.x, c.centre.y, c.radius});
  for (const auto& t : m.targets) targets.push_back({t.x, t.y});
  return {{"width", m.width}, {"height", m.height}, {"segments", segments},
          {"boxes", boxes},   {"circles", circles}, {"targets", targets}};
}

std::size_t steps_in(const ViewerData& d) {
  std::size_t n = 0;
  for (const auto& e : d.episodes) n += e.episode.trajectory.size();
  return n;
}

}  // namespace

void add_episode(ViewerData& data, ViewerEpisode e) {
  const std::size_t limit = data.max_steps > 0 ? data.max_steps : kViewerMaxSteps;
  if (e.episode.trajectory.empty() || steps_in(data) + e.episode.trajectory.size() > limit) {
    ++data.left_out;
    return;
  }
  data.episodes.push_back(std::move(e));
}

std::string markdown_html(const std::string& markdown) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at <= markdown.size()) {
    const auto nl = std::min(markdown.find('\n', at), markdown.size());
    lines.push_back(markdown.substr(at, nl - at));
    at = nl + 1;
  }
  std::string out, para;
  const auto flush = [&] {
    if (!para.empty()) out += paragraph_html(para);
    para.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& line = lines[i];
    if (starts_with(line, "```")) {
      flush();
      std::string code;
      for (++i; i < lines.size() && !starts_with(lines[i], "```"); ++i) code += lines[i] + "\n";
      out += "<pre><code>" + escape(code) + "</code></pre>\n";
    } else if (starts_with(line, "#")) {
      flush();
      const auto level = std::min<std::size_t>(6, line.find_first_not_of('#'));
      out += fmt::format("<h{0}>{1}</h{0}>\n", level, inline_html(line.substr(std::min(line.size(), level + 1))));
    } else if (starts_with(line, "|") && i + 1 < lines.size() && is_separator(lines[i + 1])) {
      flush();
      std::vector<std::string> rows;
      for (; i < lines.size() && starts_with(lines[i], "|"); ++i) rows.push_back(lines[i]);
      --i;
      out += table_html(rows);
    } else if (starts_with(line, "- ") || starts_with(line, "* ")) {
      flush();
      out += "<ul>\n";
      for (; i < lines.size() && (starts_with(lines[i], "- ") || starts_with(lines[i], "* ")); ++i) {
        out += "<li>" + inline_html(lines[i].substr(2)) + "</li>\n";
      }
      --i;
      out += "</ul>\n";
    } else if (line.find_first_not_of(' ') == std::string::npos) {
      flush();
    } else {
      para += (para.empty() ? "" : " ") + line;
    }
  }
  flush();
  return out;
}

std::string viewer_data_js(const ViewerData& data) {
  json mazes = json::object();
  for (const auto& [name, m] : data.mazes) mazes[name] = maze_json(m);
  json episodes = json::array();
  for (const auto& e : data.episodes) episodes.push_back(episode_json(e));
  const json j = {{"version", EVONAV_VERSION}, {"mazes", mazes}, {"episodes", episodes}, {"left_out", data.left_out}};
  return "window.EVONAV_DATA = " + j.dump() + ";\n";
}

std::string report_html(const std::string& markdown, const std::string& title, std::size_t episodes,
                        std::size_t left_out) {
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  page += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  page += "<title>" + escape(title) + "</title>\n" + kPageParts[0] + "</head>\n<body>\n<main>\n";
  if (episodes > 0) {
    page +=
        "<section id=\"viewer\">\n<div class=\"controls\"><label>episode <select id=\"viewer-episode\"></select>"
        "</label>\n<button id=\"viewer-back\">&#9664; step</button><button id=\"viewer-play\">play</button>"
        "<button id=\"viewer-pause\">pause</button><button id=\"viewer-step\">step &#9654;</button>\n"
        "<label>speed <select id=\"viewer-speed\"><option>5</option><option selected>20</option>"
        "<option>60</option></select> steps/s</label></div>\n"
        "<div class=\"controls\"><input type=\"range\" id=\"viewer-scrub\" min=\"0\" max=\"0\" value=\"0\"></div>\n"
        "<canvas id=\"viewer-canvas\" width=\"720\" height=\"400\"></canvas>\n"
        "<div id=\"viewer-readout\" class=\"note\"></div>\n";
    page += fmt::format(
        "<p class=\"note\">{} episodes{}. Frame k shows the pose after step k with what the robot "
        "sensed there and did next.</p>\n</section>\n",
        episodes, left_out ? fmt::format("; {} more left out (the page's size limit)", left_out) : "");
  }
  page += markdown_html(markdown);
  page += "</main>\n";
  if (episodes > 0) page += "<script src=\"report-data.js\"></script>\n";
  page += kPageParts[1];
  return page + "</body>\n</html>\n";
}

std::string write_report_html(const std::string& dir, const std::string& markdown, const std::string& title,
                              const ViewerData& data) {
  const auto js = fs::path(dir) / "report-data.js";
  if (!data.episodes.empty()) {
    io::write_file_atomic(js.string(), viewer_data_js(data));
  } else {
    std::error_code ec;
    fs::remove(js, ec);
  }
  const auto html = (fs::path(dir) / "report.html").string();
  io::write_file_atomic(html, report_html(markdown, title, data.episodes.size(), data.left_out));
  return html;
}

std::optional<std::pair<std::size_t, std::size_t>> report_data_counts(const std::string& dir) {
  const auto js = (fs::path(dir) / "report-data.js").string();
  if (!fs::is_regular_file(js)) return std::nullopt;
  const std::string text = io::read_text_file(js);
  const std::string prefix = "window.EVONAV_DATA = ";
  json j;
  const auto end = text.rfind('}');
  if (text.compare(0, prefix.size(), prefix) == 0 && end != std::string::npos && end > prefix.size()) {
    j = json::parse(text.substr(prefix.size(), end + 1 - prefix.size()), nullptr, false);
  }
  if (!j.is_object() || !j.contains("episodes") || !j["episodes"].is_array()) {
    throw io::InputError(fmt::format("{}: not a report-data.js of evonav (window.EVONAV_DATA = {{...}};)", js));
  }
  return std::make_pair(j["episodes"].size(), j.value("left_out", std::size_t{0}));
}

}  // namespace evonav::study
