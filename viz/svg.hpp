#pragma once
// A tiny SVG writer: elements are appended as text, attributes are written in the given
// order, text content and attribute values are XML-escaped. No external resources.
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace duet::viz {

// XML-escapes & < > " '.
std::string escape(std::string_view text);
// A compact number: at most `digits` decimals, trailing zeros removed, no "-0".
std::string num(double v, int digits = 2);

// Attributes in writing order: {{"fill", "red"}, {"stroke-width", "2"}}.
using Attrs = std::vector<std::pair<std::string, std::string>>;

class Svg {
 public:
  Svg(double width, double height);

  [[nodiscard]] double width() const { return width_; }
  [[nodiscard]] double height() const { return height_; }

  void open_group(const Attrs& attrs = {});
  void close_group();

  void rect(double x, double y, double w, double h, const Attrs& attrs = {});
  void line(double x1, double y1, double x2, double y2, const Attrs& attrs = {});
  void circle(double cx, double cy, double r, const Attrs& attrs = {});
  void polyline(const std::vector<std::pair<double, double>>& points, const Attrs& attrs = {});
  void polygon(const std::vector<std::pair<double, double>>& points, const Attrs& attrs = {});
  void path(const std::string& d, const Attrs& attrs = {});
  void text(double x, double y, std::string_view content, const Attrs& attrs = {});
  // A <title> child for the enclosing element group (tooltips in viewers).
  void title(std::string_view content);
  // Embeds another figure at (x, y) as a nested <svg>.
  void embed(const Svg& other, double x, double y);

  // The whole document: <svg ...> ... </svg>, newline-terminated. Open groups are closed.
  [[nodiscard]] std::string str() const;

 private:
  void element(std::string_view name, const std::string& geometry, const Attrs& attrs);
  [[nodiscard]] std::string body_closed() const;

  double width_, height_;
  std::string body_;
  int open_groups_ = 0;
};

// A path "d" string (M x y L x y ...) through the points.
std::string path_data(const std::vector<std::pair<double, double>>& points);

// "Nice" tick spacing (1, 2 or 5 times a power of ten) for about `target` ticks over `span`.
double nice_step(double span, int target);

}  // namespace duet::viz
