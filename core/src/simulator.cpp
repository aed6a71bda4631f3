#include "compensim/simulator.h"

#include <algorithm>
#include <cmath>

#include "compensim/fast_trig.h"
#include "compensim/rng.h"
#include "compensim/units.h"

namespace compensim {
namespace {

template <ErrorDistribution D>
double draw(TrialRng& rng, double width) {
  // METHOD.md §1: `uniform` — the value is the half-width (±); `gaussian` — it is σ.
  if constexpr (D == ErrorDistribution::Uniform)
    return width * rng.symmetric_unit();
  else
    return width * rng.standard_normal();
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
         s * (1 + t.a_m) * reference_field_uT * std::cos(alpha_rad) + t.P_uT + t.P_m_uT * std::cos(alpha_rad);
}

Simulator::Simulator(const Scenario& scenario)
    : scenario_(scenario),
      plan_(scenario),
      k_H_((1 + scenario.truth.a) * scenario.truth.H_uT),
      k_Z_((1 + scenario.truth.a) * scenario.truth.Z_uT),
      m_H_(scenario.truth.a_m * scenario.truth.H_uT),
      m_Z_(scenario.truth.a_m * scenario.truth.Z_uT),
      source_uT_((1 + scenario.truth.a_m) * scenario.reference_field_uT),
      gyro_rad_(deg_to_rad(scenario.errors.gyro_deg)),
      stage1_(plan_.stage1()),
      stage2_(plan_.stage2()),
      stage3_(plan_.stage3()),
      // Uniform draws lie in (−width, width): within the series' limit when the width is.
      tiny_dfm_(scenario.errors.distribution == ErrorDistribution::Uniform &&
                scenario.errors.dfm_angle_rad <= kTinyAngleSeriesLimit_rad),
      tiny_gyro_(scenario.errors.distribution == ErrorDistribution::Uniform &&
                 gyro_rad_ <= kTinyAngleSeriesLimit_rad) {}

void Simulator::simulate(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record) const {
  if (scenario_.errors.distribution == ErrorDistribution::Uniform)
    simulate_with<ErrorDistribution::Uniform>(trial_index, out, record);
  else
    simulate_with<ErrorDistribution::Gaussian>(trial_index, out, record);
}

namespace {

// The output loops are built twice, for AVX2 and for baseline x86-64, and the loader picks by
// the processor. AVX2 without FMA performs the same IEEE operations in the same order, lane by
// lane, so results are bit-identical either way (and ISO C++ mode never contracts a*b+c).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#define COMPENSIM_VECTOR_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define COMPENSIM_VECTOR_CLONES
#endif

/// sin and cos of a deviation: the four-term series when the caller knows |x| ≤ 0.02 rad
/// (branch-free, so loops over readings vectorise), otherwise the general small-angle path.
/// Both give the same values as small_angle_sincos for the same x.
template <bool Tiny>
inline SinCos deviation_trig(double x_rad) {
  if constexpr (Tiny) {
    const double x2 = x_rad * x_rad;
    constexpr double s3 = -1.0 / 6, s5 = 1.0 / 120, s7 = -1.0 / 5040;
    constexpr double c2 = -1.0 / 2, c4 = 1.0 / 24, c6 = -1.0 / 720, c8 = 1.0 / 40320;
    return {x_rad + x_rad * x2 * (s3 + x2 * (s5 + x2 * s7)),
            1.0 + x2 * (c2 + x2 * (c4 + x2 * (c6 + x2 * c8)))};
  } else {
    return small_angle_sincos(x_rad);
  }
}

/// The model's coefficients, for the output loops.
struct Coefficients {
  double k_H, k_Z, m_H, m_Z, source, P, P_m;
  // METHOD.md §1, expanded: T = (1+a)(H cos j + Z sin j)
  //   + cos α · [a_m (H cos(j+α) + Z sin(j+α)) + s (1+a_m) X_s + P_m] + P + ΔT.
  double output(Trig j, Trig alpha, double source_on, double magnetometer_uT) const {
    const double cos_sum = j.c * alpha.c - j.s * alpha.s;  // cos(j+α)
    const double sin_sum = j.s * alpha.c + j.c * alpha.s;  // sin(j+α)
    return k_H * j.c + k_Z * j.s + alpha.c * (m_H * cos_sum + m_Z * sin_sum + source_on * source + P_m) + P +
           magnetometer_uT;
  }
};

/// Outputs of readings whose carrier attitude is one (`still_j`) or each its own (`gyro`).
/// Two loops, not one with a test inside, so that each is branch-free and vectorises.
template <bool TinyDfm, bool TinyGyro>
COMPENSIM_VECTOR_CLONES void dfm_stage_outputs(const Coefficients& k, const double* cos_j,
                                               const double* sin_j, const double* cos_a, const double* sin_a,
                                               const double* gyro, const Trig* still_j, const double* dfm,
                                               const double* magnetometer, double source_on, double* out,
                                               std::size_t n) {
  if (still_j) {
    const Trig j = *still_j;
    for (std::size_t i = 0; i < n; ++i)
      out[i] = k.output(j, deviate(cos_a[i], sin_a[i], deviation_trig<TinyDfm>(dfm[i])), source_on,
                        magnetometer[i]);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const Trig j = deviate(cos_j[i], sin_j[i], deviation_trig<TinyGyro>(gyro[i]));
    out[i] =
        k.output(j, deviate(cos_a[i], sin_a[i], deviation_trig<TinyDfm>(dfm[i])), source_on, magnetometer[i]);
  }
}

template <bool TinyGyro>
COMPENSIM_VECTOR_CLONES void attitude_stage_outputs(const Coefficients& k, const double* cos_j,
                                                    const double* sin_j, Trig alpha, const double* gyro,
                                                    const double* magnetometer, double* out, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    out[i] =
        k.output(deviate(cos_j[i], sin_j[i], deviation_trig<TinyGyro>(gyro[i])), alpha, 0.0, magnetometer[i]);
}

void size_draws(TrialReadings::Draws& d, std::size_t n) {
  for (auto* v : {&d.gyro_rad, &d.dfm_rad, &d.magnetometer_uT, &d.magnetometer_on_uT})
    if (v->size() < n) v->resize(n);  // grows to the largest stage once, then never again
}

}  // namespace

Simulator::StageTrig::StageTrig(const std::vector<NominalReading>& readings) {
  for (const auto& r : readings) {
    cos_j.push_back(r.cos_j);
    sin_j.push_back(r.sin_j);
    cos_alpha.push_back(r.cos_alpha);
    sin_alpha.push_back(r.sin_alpha);
  }
}

template <ErrorDistribution D>
void Simulator::simulate_with(std::uint64_t trial_index, TrialReadings& out, DrawnErrors* record) const {
  const auto& e = scenario_.errors;
  Coefficients k{k_H_, k_Z_, m_H_, m_Z_, source_uT_, scenario_.truth.P_uT, scenario_.truth.P_m_uT};
  // docs/model.md: a constant magnetometer bias per trial, added to every output, from a stream
  // of its own (stream 0 keeps the white draws as they were).
  double magnetometer_bias_uT = 0;
  if (e.magnetometer_bias_uT > 0) {
    TrialRng bias_rng(scenario_.seed, trial_index, /*stream=*/3);
    magnetometer_bias_uT = draw<D>(bias_rng, e.magnetometer_bias_uT);
    k.P += magnetometer_bias_uT;
  }
  if (record) record->magnetometer_bias_uT = magnetometer_bias_uT;
  TrialRng rng(scenario_.seed, trial_index);
  const bool moving = plan_.moving_carrier();
  TrialReadings::Draws& d = out.draws;
  size_draws(d, std::max({stage1_.size(), stage2_.size(), stage3_.size()}));
  // The outputs below are computed from arrays of draws; the draws themselves keep the
  // per-reading order (ΔG, ΔA, ΔT …), so a trial's stream, and its results, stay as specified.
  const auto outputs = [&](const StageTrig& t, const double* gyro, const Trig* still_j, double source_on,
                           const double* magnetometer, double* result) {
    const auto n = t.size();
    const double *cj = t.cos_j.data(), *sj = t.sin_j.data(), *ca = t.cos_alpha.data(),
                 *sa = t.sin_alpha.data();
    if (tiny_dfm_ && tiny_gyro_)
      dfm_stage_outputs<true, true>(k, cj, sj, ca, sa, gyro, still_j, d.dfm_rad.data(), magnetometer,
                                    source_on, result, n);
    else if (tiny_dfm_)
      dfm_stage_outputs<true, false>(k, cj, sj, ca, sa, gyro, still_j, d.dfm_rad.data(), magnetometer,
                                     source_on, result, n);
    else if (tiny_gyro_)
      dfm_stage_outputs<false, true>(k, cj, sj, ca, sa, gyro, still_j, d.dfm_rad.data(), magnetometer,
                                     source_on, result, n);
    else
      dfm_stage_outputs<false, false>(k, cj, sj, ca, sa, gyro, still_j, d.dfm_rad.data(), magnetometer,
                                      source_on, result, n);
  };

  // Stage 1: ΔG once per stage for a still carrier, per reading for a moving one; ΔA and ΔT
  // per position (METHOD.md §1).
  const std::size_t n1 = stage1_.size();
  resize_like(out.stage1_uT, n1);
  const double still_gyro1 = moving ? 0.0 : draw<D>(rng, gyro_rad_);
  for (std::size_t i = 0; i < n1; ++i) {
    d.gyro_rad[i] = moving ? draw<D>(rng, gyro_rad_) : still_gyro1;
    d.dfm_rad[i] = draw<D>(rng, e.dfm_angle_rad);
    d.magnetometer_uT[i] = draw<D>(rng, e.magnetometer_uT);
  }
  // A still carrier's one deviation has one sine and cosine: taken once, not per reading.
  const Trig still_j1 = deviate(stage1_.cos_j[0], stage1_.sin_j[0], small_angle_sincos(still_gyro1));
  outputs(stage1_, d.gyro_rad.data(), moving ? nullptr : &still_j1, 0.0, d.magnetometer_uT.data(),
          out.stage1_uT.data());
  if (record) {
    record->stage1.resize(n1);
    for (std::size_t i = 0; i < n1; ++i)
      record->stage1[i] = {d.gyro_rad[i], d.dfm_rad[i], d.magnetometer_uT[i]};
  }

  // Stage 2: the off/on pair at one position shares its instant, so its ΔA and ΔG; each
  // output has its own ΔT.
  const std::size_t n2 = stage2_.size();
  resize_like(out.stage2_off_uT, n2);
  resize_like(out.stage2_on_uT, n2);
  const double still_gyro2 = moving ? 0.0 : draw<D>(rng, gyro_rad_);
  for (std::size_t i = 0; i < n2; ++i) {
    d.gyro_rad[i] = moving ? draw<D>(rng, gyro_rad_) : still_gyro2;
    d.dfm_rad[i] = draw<D>(rng, e.dfm_angle_rad);
    d.magnetometer_uT[i] = draw<D>(rng, e.magnetometer_uT);
    d.magnetometer_on_uT[i] = draw<D>(rng, e.magnetometer_uT);
  }
  const Trig still_j2 = deviate(stage2_.cos_j[0], stage2_.sin_j[0], small_angle_sincos(still_gyro2));
  outputs(stage2_, d.gyro_rad.data(), moving ? nullptr : &still_j2, 0.0, d.magnetometer_uT.data(),
          out.stage2_off_uT.data());
  outputs(stage2_, d.gyro_rad.data(), moving ? nullptr : &still_j2, 1.0, d.magnetometer_on_uT.data(),
          out.stage2_on_uT.data());
  if (record) {
    record->stage2_off.resize(n2);
    record->stage2_on.resize(n2);
    for (std::size_t i = 0; i < n2; ++i) {
      record->stage2_off[i] = {d.gyro_rad[i], d.dfm_rad[i], d.magnetometer_uT[i]};
      record->stage2_on[i] = {d.gyro_rad[i], d.dfm_rad[i], d.magnetometer_on_uT[i]};
    }
  }

  // Stage 3: the DFM is parked once (one ΔA); one ΔG per attitude.
  const std::size_t n3 = stage3_.size();
  resize_like(out.stage3_uT, n3);
  const double park = draw<D>(rng, e.dfm_angle_rad);
  for (std::size_t k3 = 0; k3 < n3; ++k3) {
    d.gyro_rad[k3] = draw<D>(rng, gyro_rad_);
    d.magnetometer_uT[k3] = draw<D>(rng, e.magnetometer_uT);
  }
  const Trig alpha = deviate(stage3_.cos_alpha[0], stage3_.sin_alpha[0], small_angle_sincos(park));
  if (tiny_gyro_)
    attitude_stage_outputs<true>(k, stage3_.cos_j.data(), stage3_.sin_j.data(), alpha, d.gyro_rad.data(),
                                 d.magnetometer_uT.data(), out.stage3_uT.data(), n3);
  else
    attitude_stage_outputs<false>(k, stage3_.cos_j.data(), stage3_.sin_j.data(), alpha, d.gyro_rad.data(),
                                  d.magnetometer_uT.data(), out.stage3_uT.data(), n3);
  if (record) {
    record->stage3.resize(n3);
    for (std::size_t i = 0; i < n3; ++i) record->stage3[i] = {d.gyro_rad[i], park, d.magnetometer_uT[i]};
  }
}

}  // namespace compensim
