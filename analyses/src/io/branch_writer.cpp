#include "analyses/io/branch_writer.hpp"

#include <set>

#include "analyses/io/csv.hpp"

namespace analyses {

namespace {

std::string name_or_index(const std::vector<std::string>& names, std::size_t i,
                          const std::string& prefix) {
  return i < names.size() ? names[i] : prefix + std::to_string(i);
}

// Column names of the point part: parameters, then state, then extended unknowns.
std::vector<std::string> point_columns(const cont::Branch& branch, const cont::Point& sample) {
  std::vector<std::string> columns;
  for (Eigen::Index i = 0; i < sample.p.size(); ++i)
    columns.push_back(name_or_index(branch.parameter_names, static_cast<std::size_t>(i), "p"));
  for (Eigen::Index i = 0; i < sample.x.size(); ++i)
    columns.push_back(name_or_index(branch.state_names, static_cast<std::size_t>(i), "x"));
  for (Eigen::Index i = 0; i < sample.extra.size(); ++i)
    columns.push_back(name_or_index(branch.extra_names, static_cast<std::size_t>(i), "extra"));
  return columns;
}

void write_point(CsvWriter& csv, const cont::Point& point) {
  for (double v : point.p) csv << v;
  for (double v : point.x) csv << v;
  for (double v : point.extra) csv << v;
}

std::string stable_cell(const cont::Point& point) {
  if (!point.stability_known()) return "";
  return point.stable() ? "1" : "0";
}

}  // namespace

void write_branch_csv(const cont::Branch& branch, const std::filesystem::path& file) {
  const cont::Point empty;
  const cont::Point& sample = branch.points.empty() ? empty : branch.points.front();
  std::vector<std::string> columns{"arclength"};
  for (auto& c : point_columns(branch, sample)) columns.push_back(c);
  for (const char* c : {"n_unstable", "stable", "type"}) columns.emplace_back(c);
  CsvWriter csv(file, columns);
  for (const auto& point : branch.points) {
    csv << point.arclength;
    write_point(csv, point);
    csv << point.unstable << stable_cell(point) << cont::to_label(point.type);
    csv.end_row();
  }
  csv.close();
}

void write_special_points_csv(const cont::Branch& branch, const std::filesystem::path& file) {
  const cont::Point empty;
  const cont::Point& sample = branch.points.empty() ? empty : branch.points.front();
  std::set<std::string> data_keys;
  for (const auto& sp : branch.special_points)
    for (const auto& [key, value] : sp.data) data_keys.insert(key);

  std::vector<std::string> columns{"index", "type", "label", "arclength"};
  for (auto& c : point_columns(branch, sample)) columns.push_back(c);
  for (const char* c : {"n_unstable", "stable"}) columns.emplace_back(c);
  columns.insert(columns.end(), data_keys.begin(), data_keys.end());
  CsvWriter csv(file, columns);
  for (const auto& sp : branch.special_points) {
    const cont::Point& point = sp.point(branch);
    csv << static_cast<int>(sp.index) << cont::to_name(sp.type) << sp.label << point.arclength;
    write_point(csv, point);
    csv << point.unstable << stable_cell(point);
    for (const auto& key : data_keys) {
      const auto it = sp.data.find(key);
      csv << (it == sp.data.end() ? std::numeric_limits<double>::quiet_NaN() : it->second);
    }
    csv.end_row();
  }
  csv.close();
}

nlohmann::json special_point_json(const cont::Branch& branch, const cont::SpecialPoint& sp) {
  const cont::Point& point = sp.point(branch);
  nlohmann::json parameters = nlohmann::json::object(), state = nlohmann::json::object();
  for (Eigen::Index i = 0; i < point.p.size(); ++i)
    parameters[name_or_index(branch.parameter_names, static_cast<std::size_t>(i), "p")] =
        point.p[i];
  for (Eigen::Index i = 0; i < point.x.size(); ++i)
    state[name_or_index(branch.state_names, static_cast<std::size_t>(i), "x")] = point.x[i];
  nlohmann::json eigenvalues = nlohmann::json::array();
  for (const auto& l : point.eigenvalues) eigenvalues.push_back({l.real(), l.imag()});
  nlohmann::json out{
      {"type", cont::to_name(sp.type)}, {"label", sp.label},          {"index", sp.index},
      {"arclength", point.arclength},   {"parameters", parameters},   {"state", state},
      {"n_unstable", point.unstable},   {"eigenvalues", eigenvalues}, {"data", sp.data}};
  if (point.stability_known()) out["stable"] = point.stable();
  if (point.extra.size() > 0) {
    nlohmann::json extra = nlohmann::json::object();
    for (Eigen::Index i = 0; i < point.extra.size(); ++i)
      extra[name_or_index(branch.extra_names, static_cast<std::size_t>(i), "extra")] =
          point.extra[i];
    out["extra"] = extra;
  }
  return out;
}

nlohmann::json branch_json(const cont::Branch& branch) {
  std::vector<std::string> free;
  for (int i : branch.free_parameters)
    free.push_back(name_or_index(branch.parameter_names, static_cast<std::size_t>(i), "p"));
  nlohmann::json specials = nlohmann::json::array();
  for (const auto& sp : branch.special_points) specials.push_back(special_point_json(branch, sp));
  return {{"model", branch.model},
          {"kind", branch.kind},
          {"state_names", branch.state_names},
          {"parameter_names", branch.parameter_names},
          {"free_parameters", free},
          {"points", branch.points.size()},
          {"stop_reason", branch.stop_reason},
          {"settings", branch.settings},
          {"warnings", branch.warnings},
          {"special_points", specials}};
}

}  // namespace analyses
