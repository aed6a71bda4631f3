// The linearised model, its normal equations and the Cramér–Rao bound
// (docs/accuracy-limit.md; METHOD.md §7).
#include "compensim/accuracy_limit.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "compensim/units.h"

namespace compensim {
namespace {

using SharedVector = Eigen::Matrix<double, LinearisedModel::kMaxSharedNuisances, 1>;
using SharedMatrix =
    Eigen::Matrix<double, LinearisedModel::kMaxSharedNuisances, LinearisedModel::kMaxSharedNuisances>;
using SharedByParameter = Eigen::Matrix<double, LinearisedModel::kMaxSharedNuisances, kParameterCount>;

/// θ unpacked, with the reference field: what every row of the model needs.
struct ModelPoint {
  double H, Z, a, P, a_m, P_m, X_s;
};

/// One output's value and derivatives at ε = 0 (METHOD.md §1 model, §7 derivatives):
///   f = (1+a)(H cos j + Z sin j) + a_m cos α (H cos(j+α) + Z sin(j+α)) + s (1+a_m) X_s cos α
///       + P + P_m cos α
struct Row {
  ParameterVector d_theta;  ///< ∂f/∂(H, Z, a, P, a_m, P_m)
  double f;                 ///< f(θ, 0)
  double d_gyro;            ///< ∂f/∂j (a ΔG moves the true carrier angle)
  double d_dfm;             ///< ∂f/∂α (a ΔA moves the true DFM angle)
};

template <class Output>
Row evaluate(const Output& o, const ModelPoint& t) {
  const double earth_j = t.H * o.cos_j + t.Z * o.sin_j;        // H cos j + Z sin j
  const double earth_sum = t.H * o.cos_sum + t.Z * o.sin_sum;  // H cos(j+α) + Z sin(j+α)
  const double d_earth_j = -t.H * o.sin_j + t.Z * o.cos_j;     // its derivative in j
  const double d_earth_sum = -t.H * o.sin_sum + t.Z * o.cos_sum;
  const double source_uT = o.source * t.X_s;
  Row r;
  r.d_theta << (1 + t.a) * o.cos_j + t.a_m * o.cos_alpha * o.cos_sum,  // ∂/∂H
      (1 + t.a) * o.sin_j + t.a_m * o.cos_alpha * o.sin_sum,           // ∂/∂Z
      earth_j,                                                         // ∂/∂a
      1.0,                                                             // ∂/∂P
      o.cos_alpha * (earth_sum + source_uT),                           // ∂/∂a_m
      o.cos_alpha;                                                     // ∂/∂P_m
  r.f = (1 + t.a) * earth_j + o.cos_alpha * (t.a_m * earth_sum + (1 + t.a_m) * source_uT + t.P_m) + t.P;
  r.d_gyro = (1 + t.a) * d_earth_j + t.a_m * o.cos_alpha * d_earth_sum;
  r.d_dfm = -o.sin_alpha * (t.a_m * earth_sum + (1 + t.a_m) * source_uT + t.P_m) +
            t.a_m * o.cos_alpha * d_earth_sum;
  return r;
}

ModelPoint model_point(const ParameterVector& theta, double reference_field_uT) {
  return {theta(kParamH),  theta(kParamZ),  theta(kParamA),    theta(kParamP),
          theta(kParamAm), theta(kParamPm), reference_field_uT};
}

/// The sums of the streaming accumulation (docs/accuracy-limit.md, "normal equations in O(m)"):
/// with C = C_L + Ũ Ũᵀ (C_L block-diagonal, Ũ the σ-scaled shared columns),
/// C⁻¹ = C_L⁻¹ − C_L⁻¹ Ũ (I + Ũᵀ C_L⁻¹ Ũ)⁻¹ Ũᵀ C_L⁻¹.
struct Sums {
  InformationMatrix JJ = InformationMatrix::Zero();  // Jᵀ C_L⁻¹ J
  ParameterVector Jr = ParameterVector::Zero();      // Jᵀ C_L⁻¹ r
  double rr = 0;                                     // rᵀ C_L⁻¹ r
  SharedByParameter UJ = SharedByParameter::Zero();  // Ũᵀ C_L⁻¹ J
  SharedVector Ur = SharedVector::Zero();            // Ũᵀ C_L⁻¹ r
  SharedMatrix UU = SharedMatrix::Zero();            // Ũᵀ C_L⁻¹ Ũ

  /// One output whose nuisances no other output in its block shares: C_L's entry is a scalar.
  /// Its shared part has at most two entries, (slot_g, u_g) and (slot_a, u_a); slot −1 = none.
  void add_single(const Row& row, double residual, double variance, int slot_g, double u_g, int slot_a,
                  double u_a) {
    const double w = 1.0 / variance;
    const ParameterVector wJ = w * row.d_theta;
    add_lower(wJ, row.d_theta);
    const double wr = w * residual;
    Jr += residual * wJ;
    rr += wr * residual;
    if (slot_g >= 0) {
      UJ.row(slot_g) += u_g * wJ.transpose();
      Ur(slot_g) += u_g * wr;
      UU(slot_g, slot_g) += w * u_g * u_g;
    }
    if (slot_a >= 0) {
      UJ.row(slot_a) += u_a * wJ.transpose();
      Ur(slot_a) += u_a * wr;
      UU(slot_a, slot_a) += w * u_a * u_a;
      if (slot_g >= 0) {
        UU(slot_g, slot_a) += w * u_g * u_a;
        UU(slot_a, slot_g) += w * u_g * u_a;
      }
    }
  }

  /// A stage-2 off/on pair: C_L's block is 2 × 2.
  void add_pair(const Row& off, const Row& on, double r_off, double r_on, const Eigen::Matrix2d& covariance,
                const SharedVector& u_off, const SharedVector& u_on) {
    const double det = covariance(0, 0) * covariance(1, 1) - covariance(0, 1) * covariance(1, 0);
    Eigen::Matrix2d inverse;
    inverse << covariance(1, 1), -covariance(0, 1), -covariance(1, 0), covariance(0, 0);
    inverse /= det;
    // Weighted combinations of the two rows: K [J_off; J_on], K [r_off; r_on], K [u_off; u_on].
    const ParameterVector wJ_off = inverse(0, 0) * off.d_theta + inverse(0, 1) * on.d_theta;
    const ParameterVector wJ_on = inverse(1, 0) * off.d_theta + inverse(1, 1) * on.d_theta;
    const double wr_off = inverse(0, 0) * r_off + inverse(0, 1) * r_on;
    const double wr_on = inverse(1, 0) * r_off + inverse(1, 1) * r_on;
    add_lower(wJ_off, off.d_theta);
    add_lower(wJ_on, on.d_theta);
    Jr += wr_off * off.d_theta + wr_on * on.d_theta;
    rr += r_off * wr_off + r_on * wr_on;
    UJ.noalias() += u_off * wJ_off.transpose() + u_on * wJ_on.transpose();
    Ur += wr_off * u_off + wr_on * u_on;
    const SharedVector wu_off = inverse(0, 0) * u_off + inverse(0, 1) * u_on;
    const SharedVector wu_on = inverse(1, 0) * u_off + inverse(1, 1) * u_on;
    UU.noalias() += u_off * wu_off.transpose() + u_on * wu_on.transpose();
  }

  /// JJ's lower triangle += x yᵀ's: the sum is symmetric, so half of it is enough (finish()
  /// mirrors it), and plain loops beat Eigen's generic symmetric update at this size.
  void add_lower(const ParameterVector& x, const ParameterVector& y) {
    for (int j = 0; j < kParameterCount; ++j)
      for (int i = j; i < kParameterCount; ++i) JJ(i, j) += x(i) * y(j);
  }

  void finish(NormalEquations& out) const {
    // Woodbury: subtract the shared nuisances' part through the small SPD matrix I + Ũᵀ C_L⁻¹ Ũ.
    // M's eigenvalues are ≥ 1 (identity plus a PSD term), so its explicit inverse is accurate,
    // and for a 3 × 3 matrix far cheaper than a factorisation with matrix right-hand sides.
    const SharedMatrix M_inverse = (SharedMatrix::Identity() + UU).inverse();
    const SharedByParameter MUJ = M_inverse * UJ;
    const SharedVector MUr = M_inverse * Ur;
    out.information = JJ.template selfadjointView<Eigen::Lower>();
    out.information -= UJ.transpose() * MUJ;
    out.information = 0.5 * (out.information + out.information.transpose()).eval();
    out.gradient = Jr - UJ.transpose() * MUr;
    out.weighted_residual = rr - Ur.dot(MUr);
  }
};

}  // namespace

const char* parameter_name(int parameter) {
  static const char* const names[kParameterCount] = {"H", "Z", "a", "P", "a_m", "P_m"};
  return parameter >= 0 && parameter < kParameterCount ? names[parameter] : "?";
}

ParameterVector parameters_of(const Truth& t) {
  ParameterVector theta;
  theta << t.H_uT, t.Z_uT, t.a, t.P_uT, t.a_m, t.P_m_uT;
  return theta;
}

ErrorSigmas ErrorSigmas::of(const InstrumentErrors& e) {
  // METHOD.md §7: σ = the value for gaussian, half-width/√3 for uniform.
  const double scale = e.distribution == ErrorDistribution::Uniform ? 1.0 / std::sqrt(3.0) : 1.0;
  ErrorSigmas s;
  s.magnetometer_uT = scale * e.magnetometer_uT;
  s.dfm_angle_rad = scale * e.dfm_angle_rad;
  s.gyro_rad = scale * deg_to_rad(e.gyro_deg);
  return s;
}

LinearisedModel::LinearisedModel(const Scenario& scenario, const NominalPlan& plan)
    : reference_field_uT_(scenario.reference_field_uT),
      stage1_count_(plan.stage1().size()),
      stage2_count_(plan.stage2().size()),
      stage3_count_(plan.stage3().size()) {
  const bool moving = plan.moving_carrier();
  const auto add_nuisance = [&](bool gyro, std::string name) {
    nuisance_is_gyro_.push_back(gyro);
    nuisance_names_.push_back(std::move(name));
    return static_cast<std::uint32_t>(nuisance_is_gyro_.size() - 1);
  };
  const auto add_output = [&](const NominalReading& n, double source, std::uint32_t gyro, std::uint32_t dfm) {
    const double cos_sum = n.cos_j * n.cos_alpha - n.sin_j * n.sin_alpha;
    const double sin_sum = n.sin_j * n.cos_alpha + n.cos_j * n.sin_alpha;
    outputs_.push_back({n.j_rad, n.alpha_rad, n.cos_j, n.sin_j, n.cos_alpha, n.sin_alpha, cos_sum, sin_sum,
                        source, gyro, dfm, -1, -1});
  };
  // METHOD.md §1: ΔG once per carrier attitude (one per still stage 1-2; per reading instant on
  // a moving carrier, the stage-2 pair sharing its instant; per stage-3 attitude); ΔA once per
  // DFM position (the stage-2 pair shares it; one for the parked DFM of stage 3).
  const std::uint32_t still_gyro1 = moving ? 0 : add_nuisance(true, "gyro stage1");
  for (std::size_t i = 0; i < stage1_count_; ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    const std::uint32_t gyro = moving ? add_nuisance(true, "gyro stage1" + at) : still_gyro1;
    add_output(plan.stage1()[i], 0.0, gyro, add_nuisance(false, "dfm stage1" + at));
  }
  const std::uint32_t still_gyro2 = moving ? 0 : add_nuisance(true, "gyro stage2");
  std::vector<std::uint32_t> gyro2(stage2_count_), dfm2(stage2_count_);
  for (std::size_t i = 0; i < stage2_count_; ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    gyro2[i] = moving ? add_nuisance(true, "gyro stage2" + at) : still_gyro2;
    dfm2[i] = add_nuisance(false, "dfm stage2" + at);
  }
  for (std::size_t i = 0; i < stage2_count_; ++i) add_output(plan.stage2()[i], 0.0, gyro2[i], dfm2[i]);
  for (std::size_t i = 0; i < stage2_count_; ++i) add_output(plan.stage2()[i], 1.0, gyro2[i], dfm2[i]);
  std::vector<std::uint32_t> gyro3(stage3_count_);
  for (std::size_t k = 0; k < stage3_count_; ++k)
    gyro3[k] = add_nuisance(true, "gyro stage3[" + std::to_string(k) + "]");
  const std::uint32_t park = add_nuisance(false, "dfm park");
  for (std::size_t k = 0; k < stage3_count_; ++k) add_output(plan.stage3()[k], 0.0, gyro3[k], park);

  // A nuisance is local when every output it touches lies in one covariance block (an output,
  // or a stage-2 pair); otherwise it is shared and takes a slot of the low-rank term.
  const auto block_of = [&](std::size_t output) {
    if (output < stage1_count_) return output;
    if (output < stage1_count_ + 2 * stage2_count_)
      return stage1_count_ + (output - stage1_count_) % stage2_count_;
    return output - stage2_count_;
  };
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> first_block(nuisance_count(), kNone);
  std::vector<bool> shared(nuisance_count(), false);
  for (std::size_t o = 0; o < outputs_.size(); ++o)
    for (std::uint32_t nu : {outputs_[o].gyro, outputs_[o].dfm}) {
      if (first_block[nu] == kNone)
        first_block[nu] = block_of(o);
      else if (first_block[nu] != block_of(o))
        shared[nu] = true;
    }
  std::vector<int> slot(nuisance_count(), -1);
  for (std::size_t nu = 0; nu < nuisance_count(); ++nu)
    if (shared[nu]) slot[nu] = shared_count_++;
  // By construction at most a still carrier's two stage ΔG and the park ΔA are shared.
  if (shared_count_ > kMaxSharedNuisances)
    throw std::logic_error("LinearisedModel: too many shared nuisances");
  for (Output& o : outputs_) {
    o.gyro_shared = slot[o.gyro];
    o.dfm_shared = slot[o.dfm];
  }
}

std::vector<std::string> LinearisedModel::nuisance_names() const {
  return nuisance_names_;
}

double weighting_magnetometer_sigma_uT(const ParameterVector& theta, double reference_field_uT,
                                       const ErrorSigmas& sigmas) {
  // A bound on |∂f/∂j| σ_G + |∂f/∂α| σ_A from the model's coefficients (METHOD.md §1).
  const double earth_uT = std::hypot(theta(kParamH), theta(kParamZ));
  const double a = std::fabs(theta(kParamA)), a_m = std::fabs(theta(kParamAm));
  const double angle_effect_uT =
      sigmas.gyro_rad * (1 + a + a_m) * earth_uT +
      sigmas.dfm_angle_rad *
          (a_m * earth_uT + (1 + a_m) * std::fabs(reference_field_uT) + std::fabs(theta(kParamPm)));
  const double sigma_uT = std::max(sigmas.magnetometer_uT, kRelativeMagnetometerFloor * angle_effect_uT);
  return sigma_uT > 0 ? sigma_uT : 1.0;
}

namespace {

/// The size of the angle errors' second-order effect on an output, µT: half the second
/// derivatives of METHOD.md §1's model in j and α (bounded by the model's coefficients) times σ².
double second_order_angle_effect_uT(const ParameterVector& theta, double reference_field_uT,
                                    const ErrorSigmas& s) {
  const double earth_uT = std::hypot(theta(kParamH), theta(kParamZ));
  const double a = std::fabs(theta(kParamA)), a_m = std::fabs(theta(kParamAm));
  return 0.5 *
         (s.gyro_rad * s.gyro_rad * (1 + a + a_m) * earth_uT +
          s.dfm_angle_rad * s.dfm_angle_rad *
              (4 * a_m * earth_uT + (1 + a_m) * std::fabs(reference_field_uT) + std::fabs(theta(kParamPm))));
}

}  // namespace

InformationMatrix LinearisedModel::design_information(const ParameterVector& theta) const {
  ErrorSigmas unit;
  unit.magnetometer_uT = 1.0;
  NormalEquations ne;
  normal_equations(theta, unit, nullptr, ne);
  return ne.information;
}

void LinearisedModel::normal_equations(const ParameterVector& theta, const ErrorSigmas& sigmas,
                                       const TrialReadings* readings, NormalEquations& out) const {
  const ModelPoint t = model_point(theta, reference_field_uT_);
  const double sigma_T = weighting_magnetometer_sigma_uT(theta, reference_field_uT_, sigmas);
  const double var_T = sigma_T * sigma_T, var_G = sigmas.gyro_rad * sigmas.gyro_rad,
               var_A = sigmas.dfm_angle_rad * sigmas.dfm_angle_rad;
  Sums sums;
  // The σ-scaled derivatives of an output on the shared nuisances, and its local variance.
  const auto shared_part = [&](const Output& o, const Row& row) {
    SharedVector u = SharedVector::Zero();
    if (o.gyro_shared >= 0) u(o.gyro_shared) += sigmas.gyro_rad * row.d_gyro;
    if (o.dfm_shared >= 0) u(o.dfm_shared) += sigmas.dfm_angle_rad * row.d_dfm;
    return u;
  };
  const auto local_variance = [&](const Output& o, const Row& row) {
    return var_T + (o.gyro_shared < 0 ? var_G * row.d_gyro * row.d_gyro : 0.0) +
           (o.dfm_shared < 0 ? var_A * row.d_dfm * row.d_dfm : 0.0);
  };
  const auto single = [&](const Output& o, const double* y) {
    const Row row = evaluate(o, t);
    sums.add_single(row, y ? *y - row.f : 0.0, local_variance(o, row), o.gyro_shared,
                    sigmas.gyro_rad * row.d_gyro, o.dfm_shared, sigmas.dfm_angle_rad * row.d_dfm);
  };

  for (std::size_t i = 0; i < stage1_count_; ++i)
    single(outputs_[i], readings ? &readings->stage1_uT[i] : nullptr);
  for (std::size_t i = 0; i < stage2_count_; ++i) {
    const Output& o_off = outputs_[stage1_count_ + i];
    const Output& o_on = outputs_[stage1_count_ + stage2_count_ + i];
    const Row off = evaluate(o_off, t), on = evaluate(o_on, t);
    // The pair shares its ΔA always, and its ΔG when that is local (a moving carrier).
    Eigen::Matrix2d c = var_T * Eigen::Matrix2d::Identity();
    if (o_off.dfm_shared < 0) {
      const Eigen::Vector2d d(off.d_dfm, on.d_dfm);
      c.noalias() += var_A * d * d.transpose();
    }
    if (o_off.gyro_shared < 0) {
      const Eigen::Vector2d g(off.d_gyro, on.d_gyro);
      c.noalias() += var_G * g * g.transpose();
    }
    const double r_off = readings ? readings->stage2_off_uT[i] - off.f : 0.0;
    const double r_on = readings ? readings->stage2_on_uT[i] - on.f : 0.0;
    sums.add_pair(off, on, r_off, r_on, c, shared_part(o_off, off), shared_part(o_on, on));
  }
  const std::size_t stage3_first = stage1_count_ + 2 * stage2_count_;
  for (std::size_t k = 0; k < stage3_count_; ++k)
    single(outputs_[stage3_first + k], readings ? &readings->stage3_uT[k] : nullptr);
  sums.finish(out);
}

Eigen::VectorXd LinearisedModel::outputs(const ParameterVector& theta,
                                         const Eigen::VectorXd& nuisance) const {
  const Truth truth{theta(kParamH), theta(kParamZ),  theta(kParamA),
                    theta(kParamP), theta(kParamAm), theta(kParamPm)};
  Eigen::VectorXd f(static_cast<Eigen::Index>(outputs_.size()));
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const Output& out = outputs_[o];
    f(static_cast<Eigen::Index>(o)) =
        model_output_uT(truth, reference_field_uT_, out.j_rad + nuisance(out.gyro),
                        out.alpha_rad + nuisance(out.dfm), out.source != 0.0);
  }
  return f;
}

Eigen::MatrixXd LinearisedModel::jacobian_theta(const ParameterVector& theta) const {
  const ModelPoint t = model_point(theta, reference_field_uT_);
  Eigen::MatrixXd J(static_cast<Eigen::Index>(outputs_.size()), kParameterCount);
  for (std::size_t o = 0; o < outputs_.size(); ++o)
    J.row(static_cast<Eigen::Index>(o)) = evaluate(outputs_[o], t).d_theta.transpose();
  return J;
}

Eigen::MatrixXd LinearisedModel::jacobian_nuisance(const ParameterVector& theta) const {
  const ModelPoint t = model_point(theta, reference_field_uT_);
  Eigen::MatrixXd G = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(outputs_.size()),
                                            static_cast<Eigen::Index>(nuisance_count()));
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const Row row = evaluate(outputs_[o], t);
    G(static_cast<Eigen::Index>(o), outputs_[o].gyro) += row.d_gyro;
    G(static_cast<Eigen::Index>(o), outputs_[o].dfm) += row.d_dfm;
  }
  return G;
}

Eigen::VectorXd LinearisedModel::nuisance_sigmas(const ErrorSigmas& sigmas) const {
  Eigen::VectorXd s(static_cast<Eigen::Index>(nuisance_count()));
  for (std::size_t nu = 0; nu < nuisance_count(); ++nu)
    s(static_cast<Eigen::Index>(nu)) = nuisance_is_gyro_[nu] ? sigmas.gyro_rad : sigmas.dfm_angle_rad;
  return s;
}

std::string unidentifiable_combination(const InformationMatrix& F) {
  // Scale to unit diagonal, so that the test is free of θ's units; then a (near-)zero
  // eigenvalue is a combination of θ that no reading moves.
  const double largest_diagonal = F.diagonal().maxCoeff();
  std::ostringstream why;
  if (!(largest_diagonal > 0) || !F.allFinite()) return "the readings carry no information on the unknowns";
  for (int p = 0; p < kParameterCount; ++p)
    if (!(F(p, p) > 1e-24 * largest_diagonal)) {
      why << parameter_name(p) << " does not change any reading of this plan";
      return why.str();
    }
  const ParameterVector scale = F.diagonal().cwiseSqrt().cwiseInverse();
  const InformationMatrix R = scale.asDiagonal() * F * scale.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<InformationMatrix> eigen(R);
  const auto& lambda = eigen.eigenvalues();      // ascending
  constexpr double kSingularEigenvalue = 1e-12;  // κ(R) > 10¹²: a design singular to ~1e-6
  if (lambda(0) > kSingularEigenvalue * lambda(kParameterCount - 1)) return {};
  int rank = 0;
  for (int k = 0; k < kParameterCount; ++k)
    rank += lambda(k) > kSingularEigenvalue * lambda(kParameterCount - 1);
  const ParameterVector null = eigen.eigenvectors().col(0);
  std::vector<const char*> involved;
  for (int p = 0; p < kParameterCount; ++p)
    // A low threshold: an unknown whose column is large (aₘ's, say) has a small entry even when
    // its relative change in the combination is as large as the others'.
    if (std::fabs(null(p)) > 0.01 * null.cwiseAbs().maxCoeff()) involved.push_back(parameter_name(p));
  why << "the plan cannot tell apart ";
  for (std::size_t k = 0; k < involved.size(); ++k)
    why << (k == 0 ? "" : k + 1 == involved.size() ? " and " : ", ") << involved[k];
  why << ": one combination of them changes no reading (information rank " << rank << " of "
      << kParameterCount << ")";
  return why.str();
}

double efficiency(double limit_rel_pct, double rms_rel_pct) {
  if (!(limit_rel_pct > 0) || !std::isfinite(limit_rel_pct)) return std::numeric_limits<double>::quiet_NaN();
  return limit_rel_pct / rms_rel_pct;
}

bool is_bounded_quantity(const std::string& quantity) {
  if (quantity == "field") return true;
  for (int p = 0; p < kParameterCount; ++p)
    if (quantity == parameter_name(p)) return true;
  return false;
}

double AccuracyBound::rel_pct(const std::string& quantity) const {
  if (!valid()) return std::numeric_limits<double>::quiet_NaN();
  if (quantity == "field") return field_rel_pct;
  for (int p = 0; p < kParameterCount; ++p)
    if (quantity == parameter_name(p)) return parameter[p].rel_pct;
  return std::numeric_limits<double>::quiet_NaN();
}

AccuracyBound accuracy_bound(const Scenario& scenario) {
  const NominalPlan plan(scenario);
  const LinearisedModel model(scenario, plan);
  return accuracy_bound(scenario, model, ErrorSigmas::of(scenario.errors));
}

AccuracyBound accuracy_bound(const Scenario& scenario, const LinearisedModel& model,
                             const ErrorSigmas& sigmas) {
  AccuracyBound bound;
  bound.gaussian_equivalent = scenario.errors.distribution == ErrorDistribution::Uniform;
  const ParameterVector theta = parameters_of(scenario.truth);
  const double second_order_uT = second_order_angle_effect_uT(theta, scenario.reference_field_uT, sigmas);
  bound.linearisation_ratio = second_order_uT == 0         ? 0.0
                              : sigmas.magnetometer_uT > 0 ? second_order_uT / sigmas.magnetometer_uT
                                                           : std::numeric_limits<double>::infinity();
  // Identifiability is the noise-free design's (METHOD.md §7), not the weighted information's.
  bound.unidentifiable = unidentifiable_combination(model.design_information(theta));
  if (!bound.valid()) return bound;
  if (sigmas.magnetometer_uT == 0 && sigmas.dfm_angle_rad == 0 && sigmas.gyro_rad == 0) {
    for (int p = 0; p < kParameterCount; ++p)
      bound.parameter[p].rel_pct = theta(p) != 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    bound.field_rel_pct = 0;  // no error at all: the readings give θ exactly
    return bound;
  }
  NormalEquations ne;
  model.normal_equations(theta, sigmas, nullptr, ne);
  // METHOD.md §7: the bound on q is sqrt((F⁻¹)_qq); F is inverted equilibrated for accuracy.
  const ParameterVector scale = ne.information.diagonal().cwiseSqrt().cwiseInverse();
  const InformationMatrix R = scale.asDiagonal() * ne.information * scale.asDiagonal();
  const InformationMatrix covariance =
      scale.asDiagonal() * R.ldlt().solve(InformationMatrix::Identity()) * scale.asDiagonal();
  for (int p = 0; p < kParameterCount; ++p) {
    bound.parameter[p].sd = std::sqrt(covariance(p, p));
    bound.parameter[p].rel_pct = theta(p) != 0 ? 100.0 * bound.parameter[p].sd / std::fabs(theta(p))
                                               : std::numeric_limits<double>::quiet_NaN();
  }
  bound.field_rel_pct = 100.0 * std::sqrt(covariance(kParamH, kParamH) + covariance(kParamZ, kParamZ)) /
                        std::hypot(theta(kParamH), theta(kParamZ));
  return bound;
}

}  // namespace compensim
