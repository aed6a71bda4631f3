#include "compensim/simulator.h"

#include <cmath>

#include "compensim/fast_trig.h"
#include "compensim/rng.h"
#include "compensim/units.h"

namespace compensim {
namespace {

template <ErrorDistribution D>
double draw(TrialRng& rng, double width) {
  // METHOD.md §1: `uniform` — the value is the half-width (±); `gaussian` — it is σ.
  if constexpr (D == ErrorDistribution::Uniform) return width * rng.symmetric_unit();
  else return width * rng.standard_normal();
}

/// cos and sin of (nominal + deviation) by angle addition.
struct Trig {
  double c, s;
};
inline Trig deviate(double cos_nominal, double sin_nominal, SinCos d) {
  return {cos_nominal * d.cos - sin_nominal * d.sin, sin_nominal * d.cos + cos_nominal * d.sin};
}

void resize_like(std::vector<double>& v, std::size_t n) {
  if (v.size() != n) v.resize(n);  // only when the plan changes, never per trial
}

}  // namespace

double model_output_uT(const Truth& t, double reference_field_uT, double j_rad, double alpha_rad,
                       bool source_on) {
  // METHOD.md §1 (paper eqs. 2/5/10/13 corrected).
  const double s = source_on ? 1.0 : 0.0;
  return (1 + t.a) * (t.H_uT * std::cos(j_rad) + t.Z_uT * std::sin(j_rad)) +
         t.a_m * std::cos(alpha_rad) *
             (t.H_uT * std::cos(j_rad + alpha_rad) + t.Z_uT * std::sin(j_rad + alpha_rad)) +
         s * (1 + t.a_m) * reference_field_uT * std::cos(alpha_rad) + t.P_uT +
         t.P_m_uT * std::cos(alpha_rad);
}

Simulator::Simulator(const Scenario& scenario)
    : scenario_(scenario),
      plan_(scenario),
      k_H_((1 + scenario.truth.a) * scenario.truth.H_uT),
      k_Z_((1 + scenario.truth.a) * scenario.truth.Z_uT),
      m_H_(scenario.truth.a_m * scenario.truth.H_uT),
      m_Z_(scenario.truth.a_m * scenario.truth.Z_uT),
      source_uT_((1 + scenario.truth.a_m) * scenario.reference_field_uT),
      gyro_rad_(deg_to_rad(scenario.errors.gyro_deg)) {}

void Simulator::simulate(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record) const {
  if (scenario_.errors.distribution == ErrorDistribution::Uniform)
    simulate_with<ErrorDistribution::Uniform>(trial_index, out, record);
  else
    simulate_with<ErrorDistribution::Gaussian>(trial_index, out, record);
}

template <ErrorDistribution D>
void Simulator::simulate_with(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record) const {
  const auto& e = scenario_.errors;
  const double P_uT = scenario_.truth.P_uT, P_m_uT = scenario_.truth.P_m_uT;
  TrialRng rng(scenario_.seed, trial_index);
  const bool moving = plan_.moving_carrier();

  // METHOD.md §1, expanded: T = (1+a)(H cos j + Z sin j)
  //   + cos α · [a_m (H cos(j+α) + Z sin(j+α)) + s (1+a_m) X_s + P_m] + P + ΔT.
  const auto output = [&](Trig j, Trig alpha, double source_on, double magnetometer_uT) {
    const double cos_sum = j.c * alpha.c - j.s * alpha.s;  // cos(j+α)
    const double sin_sum = j.s * alpha.c + j.c * alpha.s;  // sin(j+α)
    return k_H_ * j.c + k_Z_ * j.s +
           alpha.c * (m_H_ * cos_sum + m_Z_ * sin_sum + source_on * source_uT_ + P_m_uT) + P_uT +
           magnetometer_uT;
  };

  // Stage 1: ΔG once per stage for a still carrier, per reading for a moving one; ΔA and ΔT
  // per position (METHOD.md §1).
  const auto& s1 = plan_.stage1();
  resize_like(out.stage1_uT, s1.size());
  if (record) record->stage1.resize(s1.size());
  // A still carrier's one deviation has one sine and cosine: taken once, not per reading.
  double gyro = moving ? 0.0 : draw<D>(rng, gyro_rad_);
  SinCos gyro_trig = small_angle_sincos(gyro);
  for (std::size_t i = 0; i < s1.size(); ++i) {
    if (moving) gyro_trig = small_angle_sincos(gyro = draw<D>(rng, gyro_rad_));
    const double dfm = draw<D>(rng, e.dfm_angle_rad);
    const double mag = draw<D>(rng, e.magnetometer_uT);
    out.stage1_uT[i] = output(deviate(s1[i].cos_j, s1[i].sin_j, gyro_trig),
                              deviate(s1[i].cos_alpha, s1[i].sin_alpha, small_angle_sincos(dfm)), 0.0, mag);
    if (record) record->stage1[i] = {gyro, dfm, mag};
  }

  // Stage 2: the off/on pair at one position shares its instant, so its ΔA and ΔG; each
  // output has its own ΔT.
  const auto& s2 = plan_.stage2();
  resize_like(out.stage2_off_uT, s2.size());
  resize_like(out.stage2_on_uT, s2.size());
  if (record) {
    record->stage2_off.resize(s2.size());
    record->stage2_on.resize(s2.size());
  }
  gyro = moving ? 0.0 : draw<D>(rng, gyro_rad_);
  gyro_trig = small_angle_sincos(gyro);
  for (std::size_t i = 0; i < s2.size(); ++i) {
    if (moving) gyro_trig = small_angle_sincos(gyro = draw<D>(rng, gyro_rad_));
    const double dfm = draw<D>(rng, e.dfm_angle_rad);
    const double mag_off = draw<D>(rng, e.magnetometer_uT);
    const double mag_on = draw<D>(rng, e.magnetometer_uT);
    const Trig j = deviate(s2[i].cos_j, s2[i].sin_j, gyro_trig);
    const Trig alpha = deviate(s2[i].cos_alpha, s2[i].sin_alpha, small_angle_sincos(dfm));
    out.stage2_off_uT[i] = output(j, alpha, 0.0, mag_off);
    out.stage2_on_uT[i] = output(j, alpha, 1.0, mag_on);
    if (record) {
      record->stage2_off[i] = {gyro, dfm, mag_off};
      record->stage2_on[i] = {gyro, dfm, mag_on};
    }
  }

  // Stage 3: the DFM is parked once (one ΔA); one ΔG per attitude.
  const auto& s3 = plan_.stage3();
  resize_like(out.stage3_uT, s3.size());
  if (record) record->stage3.resize(s3.size());
  const double park = draw<D>(rng, e.dfm_angle_rad);
  const Trig alpha = deviate(s3.front().cos_alpha, s3.front().sin_alpha, small_angle_sincos(park));
  for (std::size_t k = 0; k < s3.size(); ++k) {
    const double attitude = draw<D>(rng, gyro_rad_);
    const double mag = draw<D>(rng, e.magnetometer_uT);
    out.stage3_uT[k] = output(deviate(s3[k].cos_j, s3[k].sin_j, small_angle_sincos(attitude)), alpha, 0.0, mag);
    if (record) record->stage3[k] = {attitude, park, mag};
  }
}

}  // namespace compensim
