#include "ship/hull/hull.hpp"

#include <algorithm>

namespace ship {

std::string to_string(HullForm form) {
  switch (form) {
    case HullForm::Box:
      return "box";
    case HullForm::Wigley:
      return "wigley";
    case HullForm::Sections:
      return "sections";
    case HullForm::Parametric:
      return "parametric";
    case HullForm::Offsets:
      return "offsets";
  }
  return "?";
}

Hull Hull::box(double length, double breadth, double draught_aft, double draught_fore) {
  Hull h;
  h.form_ = HullForm::Box;
  h.x_ = {-0.5 * length, 0.5 * length};
  h.breadth_ = {breadth, breadth};
  h.draught_ = {draught_aft, draught_fore};
  h.area_ = {breadth * draught_aft, breadth * draught_fore};
  h.exact_volume_ = length * breadth * 0.5 * (draught_aft + draught_fore);
  return h;
}

Hull Hull::wigley(double length, double breadth, double draught, int stations) {
  Hull h;
  h.form_ = HullForm::Wigley;
  const int n = std::max(stations, 3);
  for (int i = 0; i < n; ++i) {
    const double x = length * (-0.5 + static_cast<double>(i) / (n - 1));
    const double xi = 2.0 * x / length;
    const double shape = 1.0 - xi * xi;
    h.x_.push_back(x);
    h.breadth_.push_back(breadth * shape);
    h.draught_.push_back(draught);
    // S = 2 int_0^T (B/2) shape (1 - (z/T)^2) dz = (2/3) B T shape.
    h.area_.push_back(2.0 / 3.0 * breadth * draught * shape);
  }
  h.exact_volume_ = 4.0 * length * breadth * draught / 9.0;
  return h;
}

Hull Hull::from_sections(std::vector<double> x, std::vector<double> breadth,
                         std::vector<double> draught, std::vector<double> area, HullForm form) {
  Hull h;
  h.form_ = form;
  h.x_ = std::move(x);
  h.breadth_ = std::move(breadth);
  h.draught_ = std::move(draught);
  h.area_ = std::move(area);
  return h;
}

double Hull::volume() const {
  if (exact_volume_ >= 0.0) return exact_volume_;
  double v = 0.0;
  for (std::size_t i = 0; i + 1 < x_.size(); ++i)
    v += 0.5 * (x_[i + 1] - x_[i]) * (area_[i] + area_[i + 1]);
  return v;
}

double Hull::lcb() const {
  if (has_exact_lcb_) return exact_lcb_;
  // int x S(x) dx of the piecewise-linear S, exactly: h/6 [(2 x0 + x1) S0 + (x0 + 2 x1) S1].
  double moment = 0.0, v = 0.0;
  for (std::size_t i = 0; i + 1 < x_.size(); ++i) {
    const double h = x_[i + 1] - x_[i];
    moment +=
        h / 6.0 * ((2.0 * x_[i] + x_[i + 1]) * area_[i] + (x_[i] + 2.0 * x_[i + 1]) * area_[i + 1]);
    v += 0.5 * h * (area_[i] + area_[i + 1]);
  }
  return v > 0.0 ? moment / v : 0.0;
}

double Hull::waterplane_area() const {
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < x_.size(); ++i)
    a += 0.5 * (x_[i + 1] - x_[i]) * (breadth_[i] + breadth_[i + 1]);
  return a;
}

double Hull::max_area() const {
  return *std::max_element(area_.begin(), area_.end());
}

}  // namespace ship
