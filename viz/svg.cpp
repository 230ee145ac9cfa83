#include "viz/svg.hpp"

#include <cmath>
#include <cstdio>

namespace duet::viz {

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string num(double v, int digits) {
  if (!std::isfinite(v)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  std::string s(buf);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {
std::string attr_text(const Attrs& attrs) {
  std::string out;
  for (const auto& [k, v] : attrs) out += " " + k + "=\"" + escape(v) + "\"";
  return out;
}
std::string points_text(const std::vector<std::pair<double, double>>& points) {
  std::string out;
  for (const auto& [x, y] : points) {
    if (!out.empty()) out += ' ';
    out += num(x) + "," + num(y);
  }
  return out;
}
}  // namespace

Svg::Svg(double width, double height) : width_(width), height_(height) {}

void Svg::open_group(const Attrs& attrs) {
  body_ += "<g" + attr_text(attrs) + ">\n";
  ++open_groups_;
}

void Svg::close_group() {
  if (open_groups_ == 0) return;
  body_ += "</g>\n";
  --open_groups_;
}

void Svg::element(std::string_view name, const std::string& geometry, const Attrs& attrs) {
  body_ += "<";
  body_ += name;
  body_ += geometry + attr_text(attrs) + "/>\n";
}

void Svg::rect(double x, double y, double w, double h, const Attrs& attrs) {
  element("rect",
          " x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(std::max(w, 0.0)) +
              "\" height=\"" + num(std::max(h, 0.0)) + "\"",
          attrs);
}

void Svg::line(double x1, double y1, double x2, double y2, const Attrs& attrs) {
  element("line",
          " x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) +
              "\"",
          attrs);
}

void Svg::circle(double cx, double cy, double r, const Attrs& attrs) {
  element("circle", " cx=\"" + num(cx) + "\" cy=\"" + num(cy) + "\" r=\"" + num(r) + "\"", attrs);
}

void Svg::polyline(const std::vector<std::pair<double, double>>& points, const Attrs& attrs) {
  element("polyline", " points=\"" + points_text(points) + "\"", attrs);
}

void Svg::polygon(const std::vector<std::pair<double, double>>& points, const Attrs& attrs) {
  element("polygon", " points=\"" + points_text(points) + "\"", attrs);
}

void Svg::path(const std::string& d, const Attrs& attrs) {
  element("path", " d=\"" + escape(d) + "\"", attrs);
}

void Svg::text(double x, double y, std::string_view content, const Attrs& attrs) {
  body_ += "<text x=\"" + num(x) + "\" y=\"" + num(y) + "\"" + attr_text(attrs) + ">" +
           escape(content) + "</text>\n";
}

void Svg::title(std::string_view content) {
  body_ += "<title>" + escape(content) + "</title>\n";
}

void Svg::embed(const Svg& other, double x, double y) {
  body_ += "<svg x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(other.width_) +
           "\" height=\"" + num(other.height_) + "\" viewBox=\"0 0 " + num(other.width_) + " " +
           num(other.height_) + "\">\n" + other.body_closed() + "</svg>\n";
}

std::string Svg::body_closed() const {
  std::string out = body_;
  for (int k = 0; k < open_groups_; ++k) out += "</g>\n";
  return out;
}

std::string Svg::str() const {
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width_) +
         "\" height=\"" + num(height_) + "\" viewBox=\"0 0 " + num(width_) + " " + num(height_) +
         "\" font-family=\"sans-serif\">\n" + body_closed() + "</svg>\n";
}

std::string path_data(const std::vector<std::pair<double, double>>& points) {
  std::string d;
  for (std::size_t k = 0; k < points.size(); ++k) {
    d += (k == 0 ? "M" : " L");
    d += num(points[k].first) + " " + num(points[k].second);
  }
  return d;
}

double nice_step(double span, int target) {
  if (!(span > 0.0) || target < 1) return 1.0;
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / p;
  const double m = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return m * p;
}

}  // namespace duet::viz
