#include "analyses/io/orbit_writer.hpp"

#include <cmath>
#include <set>

#include "analyses/io/csv.hpp"

namespace analyses {

void write_multipliers_csv(const cont::OrbitBranch& family, const std::filesystem::path& file) {
  const Eigen::Index count =
      family.orbits.empty() ? 0 : family.orbits.front().floquet.values.size();
  const std::string parameter =
      family.parameter_names.at(static_cast<std::size_t>(family.free_parameters.at(0)));
  std::vector<std::string> columns{"orbit", parameter, "period", "trivial_multiplier_error"};
  for (Eigen::Index i = 0; i < count; ++i) {
    const std::string k = std::to_string(i + 1);
    columns.push_back("modulus_" + k);
    columns.push_back("argument_" + k);
    columns.push_back("log_modulus_" + k);
  }
  CsvWriter csv(file, columns);
  for (std::size_t j = 0; j < family.orbits.size(); ++j) {
    const auto& o = family.orbits[j];
    const auto& f = o.floquet;
    csv << static_cast<int>(j) << o.parameters[family.free_parameters[0]] << o.period
        << f.trivial_error;
    for (Eigen::Index i = 0; i < count; ++i) {
      const bool known = i < f.values.size();
      csv << (known ? std::abs(f.values[i]) : NAN) << (known ? std::arg(f.values[i]) : NAN)
          << (known && i < f.log_modulus.size() ? f.log_modulus[i] : NAN);
    }
    csv.end_row();
  }
  csv.close();
}

void write_orbit_profiles_csv(const cont::OrbitBranch& family, const std::filesystem::path& file,
                              int stride, int samples) {
  const std::string parameter =
      family.parameter_names.at(static_cast<std::size_t>(family.free_parameters.at(0)));
  std::vector<std::string> columns{"orbit", parameter, "period", "tau", "t"};
  for (const auto& n : family.state_names) columns.push_back(n);
  CsvWriter csv(file, columns);
  std::set<std::size_t> chosen;
  for (std::size_t j = 0; j < family.orbits.size();
       j += static_cast<std::size_t>(std::max(1, stride)))
    chosen.insert(j);
  for (const auto& sp : family.special_points) chosen.insert(sp.index);
  if (!family.orbits.empty()) chosen.insert(family.orbits.size() - 1);
  for (std::size_t j : chosen) {
    const auto& o = family.orbits[j];
    for (int s = 0; s < samples; ++s) {
      const double tau = static_cast<double>(s) / (samples - 1);
      csv << static_cast<int>(j) << o.parameters[family.free_parameters[0]] << o.period << tau
          << tau * o.period;
      for (double v : o(tau)) csv << v;
      csv.end_row();
    }
  }
  csv.close();
}

}  // namespace analyses
