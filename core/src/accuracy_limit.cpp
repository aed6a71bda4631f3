// The linearised model, its normal equations and the Cramér–Rao bound
// (docs/accuracy-limit.md §2).
#include "compensim/accuracy_limit.h"

#include <cmath>
#include <limits>
#include <sstream>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "compensim/units.h"

namespace compensim {
namespace {

/// θ unpacked, with the reference field: what every row of the model needs.
struct ModelPoint {
  double H, Z, a, P, a_m, P_m, X_s;
};

/// One output's value and derivatives at ε = 0 (docs/model.md §1, docs/accuracy-limit.md §2):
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

/// The inverse of a stage-2 pair's 2 × 2 covariance block.
Eigen::Matrix2d inverse_2x2(const Eigen::Matrix2d& covariance) {
  const double det = covariance(0, 0) * covariance(1, 1) - covariance(0, 1) * covariance(1, 0);
  Eigen::Matrix2d inverse;
  inverse << covariance(1, 1), -covariance(0, 1), -covariance(1, 0), covariance(0, 0);
  inverse /= det;
  return inverse;
}

/// The sums of the streaming accumulation (docs/accuracy-limit.md, "normal equations in O(m)"):
/// with C = C_L + Ũ Ũᵀ (C_L block-diagonal, Ũ the σ-scaled shared columns, N at most),
/// C⁻¹ = C_L⁻¹ − C_L⁻¹ Ũ (I + Ũᵀ C_L⁻¹ Ũ)⁻¹ Ũᵀ C_L⁻¹.
template <int N>
struct Sums {
  using SharedVector = Eigen::Matrix<double, N, 1>;
  using SharedMatrix = Eigen::Matrix<double, N, N>;
  using SharedByParameter = Eigen::Matrix<double, N, kParameterCount>;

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

  /// One output as add_single, its shared part a dense vector (the processes' path).
  void add_single(const Row& row, double residual, double variance, const SharedVector& u) {
    const double w = 1.0 / variance;
    const ParameterVector wJ = w * row.d_theta;
    add_lower(wJ, row.d_theta);
    const double wr = w * residual;
    Jr += residual * wJ;
    rr += wr * residual;
    UJ.noalias() += u * wJ.transpose();
    Ur += wr * u;
    UU.noalias() += (w * u) * u.transpose();
  }

  /// A stage-2 off/on pair: C_L's block is 2 × 2, `inverse` its inverse.
  void add_pair(const Row& off, const Row& on, double r_off, double r_on, const Eigen::Matrix2d& inverse,
                const SharedVector& u_off, const SharedVector& u_on) {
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
  /// Subtracts `s`, the Gauss–Markov part G_Mᵀ C_L⁻¹ [J r Ũ] T⁻¹ (…) eliminated below, from the
  /// sums: they become those of C_L + G_M Σ_M G_Mᵀ, to which the Woodbury step then applies.
  template <class Block>
  void subtract(const Block& s) {
    constexpr int p = kParameterCount;
    JJ -= s.template topLeftCorner<p, p>();  // finish() reads the lower triangle, symmetric here
    Jr -= s.template block<p, 1>(0, p);
    rr -= s(p, p);
    UJ -= s.template block<N, p>(p + 1, 0);
    Ur -= s.template block<N, 1>(p + 1, p);
    UU -= s.template block<N, N>(p + 1, p + 1);
  }
};

/// The Gauss–Markov gyro term eliminated instant by instant (docs/accuracy-limit.md, "Error
/// processes"). Its nuisances x₁ … x_n, one per instant, have the covariance σ² e^{−|tᵢ−tⱼ|/τ},
/// whose inverse Q is tridiagonal (a first-order autoregression). With G_M the outputs' ∂f/∂x
/// (each output touches its own instant's x only) and D = G_Mᵀ C_L⁻¹ G_M diagonal (a block of
/// C_L lies within one instant),
///   (C_L + G_M Σ_M G_Mᵀ)⁻¹ = C_L⁻¹ − C_L⁻¹ G_M T⁻¹ G_Mᵀ C_L⁻¹,   T = Q + D (tridiagonal),
/// and every product needs Bᵀ T⁻¹ B for B = G_Mᵀ C_L⁻¹ [J r Ũ]. With T = L diag(d) Lᵀ
/// (L unit lower bidiagonal) that is Σₖ zₖ zₖᵀ / dₖ, z = L⁻¹ B: one forward pass over the
/// instants in time order, keeping only the last instant's d and z.
template <int N>
class MarkovElimination {
 public:
  static constexpr int kColumns = kParameterCount + 1 + N;  // J, r, Ũ
  using Column = Eigen::Matrix<double, kColumns, 1>;
  using Square = Eigen::Matrix<double, kColumns, kColumns>;

  /// The plan's instants and the process's σ and τ.
  MarkovElimination(const std::vector<double>& instants_s, double sigma_rad, double tau_s)
      : instants_s_(instants_s), precision_scale_(1.0 / (sigma_rad * sigma_rad)), tau_s_(tau_s) {}

  /// One output at `instant`, its C_L entry's inverse w: B += g w [J r u], D += w g².
  void add_single(std::uint32_t instant, double g, double w, const Row& row, double residual,
                  const typename Sums<N>::SharedVector& u) {
    advance_to(instant);
    const double wg = w * g;
    B_.template head<kParameterCount>() += wg * row.d_theta;
    B_(kParameterCount) += wg * residual;
    B_.template tail<N>() += wg * u;
    D_ += wg * g;
  }
  /// A stage-2 pair at `instant`, K its C_L block's inverse.
  void add_pair(std::uint32_t instant, const Eigen::Matrix2d& K, double g_off, double g_on, const Row& off,
                const Row& on, double r_off, double r_on, const typename Sums<N>::SharedVector& u_off,
                const typename Sums<N>::SharedVector& u_on) {
    advance_to(instant);
    const Eigen::Vector2d g(g_off, g_on);
    const Eigen::Vector2d Kg = K * g;
    B_.template head<kParameterCount>() += Kg(0) * off.d_theta + Kg(1) * on.d_theta;
    B_(kParameterCount) += Kg(0) * r_off + Kg(1) * r_on;
    B_.template tail<N>() += Kg(0) * u_off + Kg(1) * u_on;
    D_ += g.dot(Kg);
  }
  /// Σₖ zₖ zₖᵀ / dₖ over every instant (call once, after the last output).
  const Square& finish() {
    for (; current_ < instants_s_.size(); ++current_) eliminate();
    return S_;
  }

 private:
  /// The exact AR(1) precision in units of 1/σ², from ρ = e^{−Δt/τ}: ρ²/(1−ρ²) = 1/expm1(2Δt/τ)
  /// and ρ/(1−ρ²) = 1/(2 sinh(Δt/τ)), without the cancellation of 1 − ρ² for Δt ≪ τ.
  double tail_weight(std::size_t k) const {  // ρₖ²/(1−ρₖ²) of the step k → k+1
    return 1.0 / std::expm1(2 * (instants_s_[k + 1] - instants_s_[k]) / tau_s_);
  }
  double coupling(std::size_t k) const {  // −ρₖ/(1−ρₖ²)
    return -0.5 / std::sinh((instants_s_[k + 1] - instants_s_[k]) / tau_s_);
  }
  /// Q_kk: 1/(1−ρ_{k−1}²) (1 for the first) + ρ_k²/(1−ρ_k²) (0 for the last).
  double diagonal(std::size_t k) const {
    const std::size_t n = instants_s_.size();
    return (k == 0 ? 1.0 : 1.0 + tail_weight(k - 1)) + (k + 1 < n ? tail_weight(k) : 0.0);
  }

  void advance_to(std::uint32_t instant) {
    while (instant > current_) {  // the outputs come in time order
      eliminate();
      ++current_;
    }
  }
  /// One step of the L D Lᵀ factorisation of T, for the current instant k.
  void eliminate() {
    const std::size_t k = current_;
    const double a = precision_scale_ * diagonal(k) + D_;
    if (k == 0) {
      d_ = a;
      z_ = B_;
    } else {
      const double b = precision_scale_ * coupling(k - 1);  // T_{k−1,k}
      const double l = b / d_;
      d_ = a - l * b;
      z_ = B_ - l * z_;
    }
    S_.noalias() += (z_ / d_) * z_.transpose();
    B_.setZero();
    D_ = 0;
  }

  const std::vector<double>& instants_s_;
  double precision_scale_, tau_s_;
  std::size_t current_ = 0;  // the instant whose outputs are being added
  Column B_ = Column::Zero(), z_ = Column::Zero();
  double D_ = 0, d_ = 0;
  Square S_ = Square::Zero();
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
  // docs/accuracy-limit.md §2: σ = the value for gaussian, half-width/√3 for uniform.
  const double scale = e.distribution == ErrorDistribution::Uniform ? 1.0 / std::sqrt(3.0) : 1.0;
  ErrorSigmas s;
  s.magnetometer_uT = scale * e.magnetometer_uT;
  s.dfm_angle_rad = scale * e.dfm_angle_rad;
  s.gyro_rad = scale * deg_to_rad(e.gyro_deg);
  // docs/error-processes.md: the constants per trial follow the scenario's convention; the
  // Gauss–Markov term is Gaussian (σ as given); the encoder's u is uniform on ±q/2, σ = q/√12.
  s.gyro_bias_rad = scale * deg_to_rad(e.gyro_bias_deg);
  s.gyro_markov_rad = deg_to_rad(e.gyro_markov_sigma_deg);
  s.gyro_markov_tau_s = e.gyro_markov_tau_s;
  s.magnetometer_bias_uT = scale * e.magnetometer_bias_uT;
  s.magnetometer_scale = scale * e.magnetometer_scale;
  if (e.dfm_encoder_bits > 0)
    s.dfm_quantisation_rad =
        2 * kPi / std::ldexp(1.0, static_cast<int>(e.dfm_encoder_bits)) / std::sqrt(12.0);
  return s;
}

bool ErrorSigmas::has_processes() const {
  return gyro_bias_rad > 0 || gyro_markov_rad > 0 || magnetometer_bias_uT > 0 || magnetometer_scale > 0 ||
         dfm_quantisation_rad > 0;
}

double ErrorSigmas::dfm_position_rad() const {
  return dfm_quantisation_rad > 0 ? std::hypot(dfm_angle_rad, dfm_quantisation_rad) : dfm_angle_rad;
}

double ErrorSigmas::gyro_reading_rad() const {
  return gyro_bias_rad > 0 || gyro_markov_rad > 0
             ? std::sqrt(gyro_rad * gyro_rad + gyro_bias_rad * gyro_bias_rad +
                         gyro_markov_rad * gyro_markov_rad)
             : gyro_rad;
}

LinearisedModel::LinearisedModel(const Scenario& scenario, const NominalPlan& plan)
    : reference_field_uT_(scenario.reference_field_uT),
      stage1_count_(plan.stage1().size()),
      stage2_count_(plan.stage2().size()),
      stage3_count_(plan.stage3().size()) {
  const bool moving = plan.moving_carrier();
  const auto add_kind = [&](Nuisance kind, std::string name) {
    nuisance_kind_.push_back(kind);
    nuisance_names_.push_back(std::move(name));
    return static_cast<std::uint32_t>(nuisance_kind_.size() - 1);
  };
  const auto add_nuisance = [&](bool gyro, std::string name) {
    return add_kind(gyro ? Nuisance::Gyro : Nuisance::Dfm, std::move(name));
  };
  const auto add_output = [&](const NominalReading& n, double source, std::uint32_t gyro, std::uint32_t dfm) {
    const double cos_sum = n.cos_j * n.cos_alpha - n.sin_j * n.sin_alpha;
    const double sin_sum = n.sin_j * n.cos_alpha + n.cos_j * n.sin_alpha;
    outputs_.push_back({n.j_rad, n.alpha_rad, n.cos_j, n.sin_j, n.cos_alpha, n.sin_alpha, cos_sum, sin_sum,
                        source, gyro, dfm, -1, -1, n.instant});
  };
  // docs/model.md §2: ΔG once per carrier attitude (NominalReading::attitude: one per still stage
  // 1-2, one per instant otherwise, so a stage-2 pair and a stage begun at the instant the one
  // before ended share theirs); ΔA once per DFM position (the stage-2 pair shares it; one for
  // the parked DFM of stage 3).
  std::vector<std::uint32_t> gyro_of_attitude(plan.attitude_count(), ~std::uint32_t{0});
  const auto gyro = [&](const NominalReading& n, const std::string& name) {
    std::uint32_t& nu = gyro_of_attitude[n.attitude];
    if (nu == ~std::uint32_t{0}) nu = add_nuisance(true, name);
    return nu;
  };
  const auto at = [](std::size_t i) { return "[" + std::to_string(i) + "]"; };
  if (!moving) gyro(plan.stage1().front(), "gyro stage1");
  for (std::size_t i = 0; i < stage1_count_; ++i) {
    const std::uint32_t gyro1 = gyro(plan.stage1()[i], "gyro stage1" + at(i));  // before its ΔA
    add_output(plan.stage1()[i], 0.0, gyro1, add_nuisance(false, "dfm stage1" + at(i)));
  }
  if (!moving) gyro(plan.stage2().front(), "gyro stage2");
  std::vector<std::uint32_t> gyro2(stage2_count_), dfm2(stage2_count_);
  for (std::size_t i = 0; i < stage2_count_; ++i) {
    gyro2[i] = gyro(plan.stage2()[i], "gyro stage2" + at(i));
    dfm2[i] = add_nuisance(false, "dfm stage2" + at(i));
  }
  for (std::size_t i = 0; i < stage2_count_; ++i) add_output(plan.stage2()[i], 0.0, gyro2[i], dfm2[i]);
  for (std::size_t i = 0; i < stage2_count_; ++i) add_output(plan.stage2()[i], 1.0, gyro2[i], dfm2[i]);
  std::vector<std::uint32_t> gyro3(stage3_count_);
  for (std::size_t k = 0; k < stage3_count_; ++k) gyro3[k] = gyro(plan.stage3()[k], "gyro stage3" + at(k));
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
  // By construction at most three are shared: a still carrier's two stage ΔG (or one, where
  // stage 2 begins at stage 1's last instant) and the park ΔA; a moving carrier's park ΔA and
  // the ΔG of an instant two stages share (stages 1-2, stages 2-3).
  if (shared_count_ > kMaxSharedNuisances)
    throw std::logic_error("LinearisedModel: too many shared nuisances");
  for (Output& o : outputs_) {
    o.gyro_shared = slot[o.gyro];
    o.dfm_shared = slot[o.dfm];
  }

  // The error processes' nuisances (docs/error-processes.md), in the dense forms whether on or
  // not: the gyro bias, the magnetometer bias and scale factor, the Gauss–Markov term per instant.
  gyro_bias_ = add_kind(Nuisance::GyroBias, "gyro bias");
  magnetometer_bias_ = add_kind(Nuisance::MagnetometerBias, "magnetometer bias");
  magnetometer_scale_ = add_kind(Nuisance::MagnetometerScale, "magnetometer scale");
  instants_s_ = plan.instants_s();
  markov_first_ = static_cast<std::uint32_t>(nuisance_count());
  for (std::size_t k = 0; k < instants_s_.size(); ++k)
    add_kind(Nuisance::GyroMarkov, "gyro markov[" + std::to_string(k) + "]");
  // The Gauss–Markov elimination runs over the outputs in the order normal_equations adds them
  // (stage 1, the stage-2 pairs, stage 3), which must be time order.
  std::uint32_t last_instant = 0;
  const auto in_time_order = [&](std::size_t o) {
    const bool ok = outputs_[o].instant >= last_instant;
    last_instant = outputs_[o].instant;
    return ok;
  };
  for (std::size_t o = 0; o < stage1_count_ + stage2_count_; ++o)
    if (!in_time_order(o)) throw std::logic_error("LinearisedModel: readings out of time order");
  for (std::size_t o = stage1_count_ + 2 * stage2_count_; o < outputs_.size(); ++o)
    if (!in_time_order(o)) throw std::logic_error("LinearisedModel: readings out of time order");
}

std::vector<std::string> LinearisedModel::nuisance_names() const {
  return nuisance_names_;
}

double weighting_magnetometer_sigma_uT(const ParameterVector& theta, double reference_field_uT,
                                       const ErrorSigmas& sigmas) {
  // A bound on |∂f/∂j| σ_G + |∂f/∂α| σ_A from the model's coefficients (docs/model.md §1), with the
  // local angle errors only: the white ΔG, and ΔA with the encoder's stop. The processes shared
  // by many outputs (the gyro bias and drift, the magnetometer bias and scale factor,
  // docs/error-processes.md) enter C through their own columns; as a floor of the white σ_T
  // they would act as white noise of 10⁻⁴ of their size on every output, which for a large bias
  // exceeds the magnetometer's own σ_T and degrades every bound. They set the floor only when
  // nothing local is left (an error budget's one-source runs of a process).
  const double earth_uT = std::hypot(theta(kParamH), theta(kParamZ));
  const double a = std::fabs(theta(kParamA)), a_m = std::fabs(theta(kParamAm));
  const double output_uT = (1 + a + a_m) * earth_uT + (1 + a_m) * std::fabs(reference_field_uT) +
                           std::fabs(theta(kParamP)) + std::fabs(theta(kParamPm));
  const double dfm_effect_uT =
      a_m * earth_uT + (1 + a_m) * std::fabs(reference_field_uT) + std::fabs(theta(kParamPm));
  const double gyro_effect_uT = (1 + a + a_m) * earth_uT;
  double floor_basis_uT = sigmas.gyro_rad * gyro_effect_uT + sigmas.dfm_position_rad() * dfm_effect_uT;
  if (floor_basis_uT == 0)
    floor_basis_uT = std::hypot(sigmas.gyro_bias_rad, sigmas.gyro_markov_rad) * gyro_effect_uT +
                     sigmas.magnetometer_bias_uT + sigmas.magnetometer_scale * output_uT;
  const double sigma_uT = std::max(sigmas.magnetometer_uT, kRelativeMagnetometerFloor * floor_basis_uT);
  return sigma_uT > 0 ? sigma_uT : 1.0;
}

namespace {

/// The size of the angle errors' second-order effect on an output, µT: half the second
/// derivatives of docs/model.md §1's model in j and α (bounded by the model's coefficients) times σ².
double second_order_angle_effect_uT(const ParameterVector& theta, double reference_field_uT,
                                    const ErrorSigmas& s) {
  const double earth_uT = std::hypot(theta(kParamH), theta(kParamZ));
  const double a = std::fabs(theta(kParamA)), a_m = std::fabs(theta(kParamAm));
  // The processes' angle errors add to the white ones in each reading (docs/error-processes.md).
  const double gyro_rad = s.gyro_reading_rad(), dfm_rad = s.dfm_position_rad();
  return 0.5 *
         (gyro_rad * gyro_rad * (1 + a + a_m) * earth_uT +
          dfm_rad * dfm_rad *
              (4 * a_m * earth_uT + (1 + a_m) * std::fabs(reference_field_uT) + std::fabs(theta(kParamPm))));
}

/// An output's variance from its own nuisances: σ_T², and its ΔG and ΔA where they are local to
/// it (docs/accuracy-limit.md); shared ones enter through the Woodbury term instead.
template <class Output, class Row>
double local_output_variance(const Output& o, const Row& row, double var_T, double var_G, double var_A) {
  return var_T + (o.gyro_shared < 0 ? var_G * row.d_gyro * row.d_gyro : 0.0) +
         (o.dfm_shared < 0 ? var_A * row.d_dfm * row.d_dfm : 0.0);
}

/// The covariance of a stage-2 off/on pair from its own nuisances: the pair shares its ΔA
/// always, and its ΔG when that is local (a moving carrier).
template <class Output, class Row>
Eigen::Matrix2d pair_covariance(const Output& o_off, const Row& off, const Row& on, double var_T,
                                double var_G, double var_A) {
  Eigen::Matrix2d c = var_T * Eigen::Matrix2d::Identity();
  if (o_off.dfm_shared < 0) {
    const Eigen::Vector2d d(off.d_dfm, on.d_dfm);
    c.noalias() += var_A * d * d.transpose();
  }
  if (o_off.gyro_shared < 0) {
    const Eigen::Vector2d g(off.d_gyro, on.d_gyro);
    c.noalias() += var_G * g * g.transpose();
  }
  return c;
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
  if (sigmas.has_processes()) return process_normal_equations(theta, sigmas, readings, out);
  using Sums = compensim::Sums<kMaxSharedNuisances>;
  using SharedVector = Sums::SharedVector;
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
    return local_output_variance(o, row, var_T, var_G, var_A);
  };
  const auto single = [&](const Output& o, const double* y) {
    const Row row = evaluate(o, t);
    sums.add_single(row, y ? *y - row.f : 0.0, local_variance(o, row), o.gyro_shared,
                    sigmas.gyro_rad * row.d_gyro, o.dfm_shared, sigmas.dfm_angle_rad * row.d_dfm);
  };
  const auto pair = [&](const Output& o_off, const Output& o_on, const double* y_off, const double* y_on) {
    const Row off = evaluate(o_off, t), on = evaluate(o_on, t);
    const Eigen::Matrix2d c = pair_covariance(o_off, off, on, var_T, var_G, var_A);
    const double r_off = y_off ? *y_off - off.f : 0.0, r_on = y_on ? *y_on - on.f : 0.0;
    sums.add_pair(off, on, r_off, r_on, inverse_2x2(c), shared_part(o_off, off), shared_part(o_on, on));
  };
  for_each_block(readings, single, pair);
  sums.finish(out);
}

template <class Single, class Pair>
void LinearisedModel::for_each_block(const TrialReadings* readings, Single&& single, Pair&& pair) const {
  for (std::size_t i = 0; i < stage1_count_; ++i)
    single(outputs_[i], readings ? &readings->stage1_uT[i] : nullptr);
  for (std::size_t i = 0; i < stage2_count_; ++i)
    pair(outputs_[stage1_count_ + i], outputs_[stage1_count_ + stage2_count_ + i],
         readings ? &readings->stage2_off_uT[i] : nullptr, readings ? &readings->stage2_on_uT[i] : nullptr);
  const std::size_t stage3_first = stage1_count_ + 2 * stage2_count_;
  for (std::size_t k = 0; k < stage3_count_; ++k)
    single(outputs_[stage3_first + k], readings ? &readings->stage3_uT[k] : nullptr);
}

void LinearisedModel::process_normal_equations(const ParameterVector& theta, const ErrorSigmas& sigmas,
                                               const TrialReadings* readings, NormalEquations& out) const {
  // docs/accuracy-limit.md §4: the shared slots are the nuisances of docs/accuracy-limit.md §1 (at most
  // three) and then one per process bias; the Gauss–Markov term is eliminated instant by instant.
  constexpr int N = kMaxSharedNuisances + kProcessColumns;
  constexpr int kGyroBiasSlot = kMaxSharedNuisances, kMagnetometerBiasSlot = kMaxSharedNuisances + 1,
                kScaleSlot = kMaxSharedNuisances + 2;
  using Sums = compensim::Sums<N>;
  using SharedVector = Sums::SharedVector;
  const ModelPoint t = model_point(theta, reference_field_uT_);
  const double sigma_T = weighting_magnetometer_sigma_uT(theta, reference_field_uT_, sigmas);
  const double sigma_A = sigmas.dfm_position_rad();  // white ΔA and the encoder's u, per position
  const double var_T = sigma_T * sigma_T, var_G = sigmas.gyro_rad * sigmas.gyro_rad,
               var_A = sigma_A * sigma_A;
  const bool markov = sigmas.gyro_markov_rad > 0;
  Sums sums;
  MarkovElimination<N> elimination(instants_s_, markov ? sigmas.gyro_markov_rad : 1.0,
                                   sigmas.gyro_markov_tau_s);
  const auto shared_part = [&](const Output& o, const Row& row) {
    SharedVector u = SharedVector::Zero();
    if (o.gyro_shared >= 0) u(o.gyro_shared) += sigmas.gyro_rad * row.d_gyro;
    if (o.dfm_shared >= 0) u(o.dfm_shared) += sigma_A * row.d_dfm;
    u(kGyroBiasSlot) = sigmas.gyro_bias_rad * row.d_gyro;  // ∂f/∂b_G = ∂f/∂j
    // ∂f/∂b_T = 1 is P's own column (docs/model.md §1: P enters every output with coefficient 1),
    // and a covariance along a column of G_θ changes neither the GLS estimate nor any other
    // parameter's bound: it only adds σ_b² to P's (accuracy_bound). Kept out of C, it cannot
    // swamp the information through the Woodbury term (docs/accuracy-limit.md, "Error processes").
    u(kMagnetometerBiasSlot) = 0;
    u(kScaleSlot) = sigmas.magnetometer_scale * row.f;  // ∂f/∂s = f(θ, 0)
    return u;
  };
  const auto local_variance = [&](const Output& o, const Row& row) {
    return local_output_variance(o, row, var_T, var_G, var_A);
  };
  const auto single = [&](const Output& o, const double* y) {
    const Row row = evaluate(o, t);
    const double residual = y ? *y - row.f : 0.0, variance = local_variance(o, row);
    const SharedVector u = shared_part(o, row);
    sums.add_single(row, residual, variance, u);
    if (markov) elimination.add_single(o.instant, row.d_gyro, 1.0 / variance, row, residual, u);
  };

  const auto pair = [&](const Output& o_off, const Output& o_on, const double* y_off, const double* y_on) {
    const Row off = evaluate(o_off, t), on = evaluate(o_on, t);
    const Eigen::Matrix2d c = pair_covariance(o_off, off, on, var_T, var_G, var_A);
    const double r_off = y_off ? *y_off - off.f : 0.0, r_on = y_on ? *y_on - on.f : 0.0;
    const Eigen::Matrix2d K = inverse_2x2(c);
    const SharedVector u_off = shared_part(o_off, off), u_on = shared_part(o_on, on);
    sums.add_pair(off, on, r_off, r_on, K, u_off, u_on);
    if (markov)
      elimination.add_pair(o_off.instant, K, off.d_gyro, on.d_gyro, off, on, r_off, r_on, u_off, u_on);
  };
  for_each_block(readings, single, pair);
  if (markov) sums.subtract(elimination.finish());
  sums.finish(out);
}

Eigen::VectorXd LinearisedModel::outputs(const ParameterVector& theta,
                                         const Eigen::VectorXd& nuisance) const {
  const Truth truth{theta(kParamH), theta(kParamZ),  theta(kParamA),
                    theta(kParamP), theta(kParamAm), theta(kParamPm)};
  Eigen::VectorXd f(static_cast<Eigen::Index>(outputs_.size()));
  for (std::size_t o = 0; o < outputs_.size(); ++o) {
    const Output& out = outputs_[o];
    // docs/error-processes.md: j = ĵ + ΔG + b_G + x(t), y = (1 + s) T + b_T.
    const double gyro_rad = nuisance(out.gyro) + nuisance(gyro_bias_) + nuisance(markov_first_ + out.instant);
    f(static_cast<Eigen::Index>(o)) =
        (1 + nuisance(magnetometer_scale_)) *
            model_output_uT(truth, reference_field_uT_, out.j_rad + gyro_rad,
                            out.alpha_rad + nuisance(out.dfm), out.source != 0.0) +
        nuisance(magnetometer_bias_);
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
    const auto i = static_cast<Eigen::Index>(o);
    G(i, outputs_[o].gyro) += row.d_gyro;
    G(i, outputs_[o].dfm) += row.d_dfm;
    G(i, gyro_bias_) += row.d_gyro;
    G(i, magnetometer_bias_) += 1.0;
    G(i, magnetometer_scale_) += row.f;
    G(i, markov_first_ + outputs_[o].instant) += row.d_gyro;
  }
  return G;
}

Eigen::MatrixXd LinearisedModel::nuisance_covariance(const ErrorSigmas& sigmas) const {
  const auto q = static_cast<Eigen::Index>(nuisance_count());
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(q, q);
  const double dfm_rad = sigmas.dfm_position_rad();
  for (Eigen::Index nu = 0; nu < q; ++nu) {
    switch (nuisance_kind_[static_cast<std::size_t>(nu)]) {
      case Nuisance::Gyro:
        sigma(nu, nu) = sigmas.gyro_rad * sigmas.gyro_rad;
        break;
      case Nuisance::Dfm:
        sigma(nu, nu) = dfm_rad * dfm_rad;
        break;
      case Nuisance::GyroBias:
        sigma(nu, nu) = sigmas.gyro_bias_rad * sigmas.gyro_bias_rad;
        break;
      case Nuisance::MagnetometerBias:
        sigma(nu, nu) = sigmas.magnetometer_bias_uT * sigmas.magnetometer_bias_uT;
        break;
      case Nuisance::MagnetometerScale:
        sigma(nu, nu) = sigmas.magnetometer_scale * sigmas.magnetometer_scale;
        break;
      case Nuisance::GyroMarkov:
        // docs/error-processes.md: E[x(tᵢ) x(tⱼ)] = σ² e^{−|tᵢ−tⱼ|/τ}.
        for (std::size_t k = 0; k < instants_s_.size(); ++k)
          sigma(nu, markov_first_ + static_cast<Eigen::Index>(k)) =
              sigmas.gyro_markov_rad * sigmas.gyro_markov_rad *
              std::exp(
                  -std::fabs(instants_s_[static_cast<std::size_t>(nu - markov_first_)] - instants_s_[k]) /
                  sigmas.gyro_markov_tau_s);
        break;
    }
  }
  return sigma;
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

bool AccuracyBound::divisor_doubtful() const {
  return valid() && parameter[kParamAm].rel_pct > kDivisorLimitPct;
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
  // The encoder's u is uniform whatever the distribution (docs/error-processes.md).
  bound.gaussian_equivalent = scenario.errors.distribution == ErrorDistribution::Uniform ||
                              (scenario.errors.dfm_encoder_bits > 0 && sigmas.dfm_quantisation_rad > 0);
  const ParameterVector theta = parameters_of(scenario.truth);
  const double second_order_uT = second_order_angle_effect_uT(theta, scenario.reference_field_uT, sigmas);
  bound.linearisation_ratio = second_order_uT == 0         ? 0.0
                              : sigmas.magnetometer_uT > 0 ? second_order_uT / sigmas.magnetometer_uT
                                                           : std::numeric_limits<double>::infinity();
  // Identifiability is the noise-free design's (docs/accuracy-limit.md §6), not the weighted information's.
  bound.unidentifiable = unidentifiable_combination(model.design_information(theta));
  if (!bound.valid()) return bound;
  if (sigmas.magnetometer_uT == 0 && sigmas.dfm_angle_rad == 0 && sigmas.gyro_rad == 0 &&
      !sigmas.has_processes()) {
    for (int p = 0; p < kParameterCount; ++p)
      bound.parameter[p].rel_pct = theta(p) != 0 ? 0.0 : std::numeric_limits<double>::quiet_NaN();
    bound.field_rel_pct = 0;  // no error at all: the readings give θ exactly
    return bound;
  }
  NormalEquations ne;
  model.normal_equations(theta, sigmas, nullptr, ne);
  // docs/accuracy-limit.md §2: the bound on q is sqrt((F⁻¹)_qq); F is inverted equilibrated for accuracy.
  const ParameterVector scale = ne.information.diagonal().cwiseSqrt().cwiseInverse();
  const InformationMatrix R = scale.asDiagonal() * ne.information * scale.asDiagonal();
  const InformationMatrix covariance =
      scale.asDiagonal() * R.ldlt().solve(InformationMatrix::Identity()) * scale.asDiagonal();
  // The magnetometer bias, kept out of C (process_normal_equations), adds its variance to P's.
  const double var_P_from_bias_uT2 = sigmas.magnetometer_bias_uT * sigmas.magnetometer_bias_uT;
  for (int p = 0; p < kParameterCount; ++p) {
    bound.parameter[p].sd = std::sqrt(covariance(p, p) + (p == kParamP ? var_P_from_bias_uT2 : 0.0));
    bound.parameter[p].rel_pct = theta(p) != 0 ? 100.0 * bound.parameter[p].sd / std::fabs(theta(p))
                                               : std::numeric_limits<double>::quiet_NaN();
  }
  bound.field_rel_pct = 100.0 * std::sqrt(covariance(kParamH, kParamH) + covariance(kParamZ, kParamZ)) /
                        std::hypot(theta(kParamH), theta(kParamZ));
  return bound;
}

}  // namespace compensim
