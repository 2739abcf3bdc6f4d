#include "ship/hydrostatics/wave_righting_lever_variation.hpp"

#include <stdexcept>

namespace ship {

WaveRightingLeverVariation::WaveRightingLeverVariation(const HullIntegrator& hull, const Loading& g,
                                                       const RegularWave& wave,
                                                       const CalmWaterRightingLever& calm,
                                                       int positions, int headings,
                                                       const Attitude& upright_guess,
                                                       const EquilibriumOptions& options)
    : height_(wave.height) {
  const int heels = static_cast<int>(calm.values().size());
  if (headings < 4 || headings % 2)
    throw std::invalid_argument("wave GZ variation: need an even number >= 4 of headings");
  spacing_ = 2.0 * kPi / headings;
  nodes_.resize(static_cast<std::size_t>(headings));
  for (int m = 0; m <= headings / 2; ++m) {
    const WaveRightingLeverTable table(hull, g, wave, m * spacing_, heels, positions, upright_guess,
                                       options);
    Eigen::MatrixXd d = table.values();
    for (int i = 0; i < heels; ++i) d.row(i).array() -= calm.values()[static_cast<std::size_t>(i)];
    nodes_[static_cast<std::size_t>(m)] = std::move(d);
  }
  // The mirror image: heading node headings - m is -chi_m, heel node (heels - i) mod heels -phi_i.
  for (int m = headings / 2 + 1; m < headings; ++m) {
    const Eigen::MatrixXd& source = nodes_[static_cast<std::size_t>(headings - m)];
    Eigen::MatrixXd d(source.rows(), source.cols());
    for (int i = 0; i < heels; ++i) d.row(i) = -source.row((heels - i) % heels);
    nodes_[static_cast<std::size_t>(m)] = std::move(d);
  }
  // Collocation along the heading (each (heel, position) pair one data set), then each heading
  // node's bicubic spline of the coefficients.
  Eigen::MatrixXd along(headings, heels * positions);
  for (int m = 0; m < headings; ++m)
    along.row(m) = Eigen::Map<const Eigen::RowVectorXd>(nodes_[static_cast<std::size_t>(m)].data(),
                                                        heels * positions);
  const Eigen::MatrixXd coefficients = detail::periodic_bspline_coefficients(along);
  for (int m = 0; m < headings; ++m) {
    const Eigen::RowVectorXd flat = coefficients.row(m);  // column-major (heel, position)
    const Eigen::MatrixXd slice = Eigen::Map<const Eigen::MatrixXd>(flat.data(), heels, positions);
    slices_.emplace_back(-kPi, 2.0 * kPi, 0.0, 1.0, slice);
  }
}

}  // namespace ship
