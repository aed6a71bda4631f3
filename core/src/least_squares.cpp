#include "compensim/least_squares.h"

#include <cmath>
#include <sstream>

namespace compensim {

Eigen::MatrixXd least_squares_operator(const Eigen::MatrixXd& design) {
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(design);
  return qr.solve(Eigen::MatrixXd::Identity(design.rows(), design.rows()));
}

std::string rank_deficiency(const Eigen::MatrixXd& design, const std::vector<std::string>& column_names) {
  const auto rows = design.rows(), cols = design.cols();
  std::ostringstream why;
  if (rows < cols) {
    why << "only " << rows << " equation" << (rows == 1 ? "" : "s") << " for " << cols
        << " unknowns; the grid needs more positions";
    return why.str();
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(design, Eigen::ComputeFullV);
  const auto& sigma = svd.singularValues();
  const double largest = sigma(0);
  if (largest > 0 && sigma(cols - 1) > kDegenerateSingularRatio * largest) return {};

  int rank = 0;
  for (Eigen::Index k = 0; k < cols; ++k)
    if (sigma(k) > kDegenerateSingularRatio * largest) ++rank;
  // The right singular vector of the smallest singular value is the combination of columns
  // that vanishes: its large entries name the columns that depend on one another.
  const Eigen::VectorXd null = svd.matrixV().col(cols - 1);
  std::vector<std::string> involved;
  for (Eigen::Index k = 0; k < cols; ++k)
    if (std::fabs(null(k)) > 0.1 * null.cwiseAbs().maxCoeff()) involved.push_back(column_names[k]);

  if (involved.size() == 1) {
    why << "the column " << involved[0] << " is zero on this grid";
  } else {
    why << "the columns ";
    for (std::size_t k = 0; k < involved.size(); ++k)
      why << (k == 0 ? "" : k + 1 == involved.size() ? " and " : ", ") << involved[k];
    why << (involved.size() == 2 ? " are proportional" : " are linearly dependent") << " on this grid";
  }
  why << " (rank " << rank << " of " << cols << ")";
  return why.str();
}

}  // namespace compensim
