// The per-lane formulas both simulation paths share (core/src/lane_maths.hpp,
// metric_sums.hpp, Biquad::step, strut_law's gas law and lock test), in both their
// arithmetics, against hand-worked values. Since the kernel and the reference loop now call
// the same formula, their agreement (test_batch_kernel.cpp) no longer checks the formula
// itself: these do. The inputs are binary-exact where the answer is, so plain and fused
// must give the closed form to the bit.
#include <catch2/catch.hpp>

#include <cmath>

#include "../core/src/lane_maths.hpp"
#include "../core/src/metric_sums.hpp"
#include "hydroride/constants.hpp"
#include "hydroride/iso2631.hpp"
#include "hydroride/strut_law.hpp"

using namespace hydroride;
using namespace hydroride::detail;

namespace {

// A truck's corners: front axle 2 m ahead of the CG, rear 3 m behind, struts 1 m either side.
constexpr double kX[kCorners] = {2.0, 2.0, -3.0, -3.0};
constexpr double kY[kCorners] = {1.0, -1.0, 1.0, -1.0};
constexpr double kDev[kCorners] = {100.0, 50.0, 20.0, 10.0};

template <bool kFused>
NetMoments sample_net_moments() {
  // m_s h_p = 4, m_s h_r = 5, m_s g h_p = 40, m_s g h_r = 50; theta 0.5, phi 0.25; braking
  // a_x = -2, a left turn a_y = 1.
  return net_moments<kFused>(kX, kY, kDev, 4.0, 5.0, 40.0, 50.0, 0.5, 0.25, -2.0, 1.0);
}

}  // namespace

TEST_CASE("the compensation's unbalanced moments are docs/model.md 5's, in both arithmetics") {
  // M_net,y = -m_s h_p a_x + m_s g h_p theta - sum x_i dFs_i = 8 + 20 - 210
  // M_net,x =  m_s h_r a_y + m_s g h_r phi   + sum y_i dFs_i = 5 + 12.5 + 60
  for (const NetMoments m : {sample_net_moments<false>(), sample_net_moments<true>()}) {
    CHECK(m.pitch_Nm == -182.0);
    CHECK(m.roll_Nm == 77.5);
  }
}

TEST_CASE("the body's accelerations are docs/model.md 2's, in both arithmetics") {
  // m_s = 1/0.5, I_y = 1/0.25, I_x = 1/0.125; the moments as above but with the strut
  // forces: -210 - 4 (-2) + 40 (0.5) = -182 and 60 + 5 + 12.5 = 77.5.
  for (const BodyAccelerations a :
       {body_accelerations<false>(kX, kY, kDev, 0.5, 0.25, 0.125, 4.0, 5.0, 40.0, 50.0, 0.5, 0.25, -2.0, 1.0),
        body_accelerations<true>(kX, kY, kDev, 0.5, 0.25, 0.125, 4.0, 5.0, 40.0, 50.0, 0.5, 0.25, -2.0, 1.0)}) {
    CHECK(a.heave == 180.0 * 0.5);
    CHECK(a.pitch == -182.0 * 0.25);
    CHECK(a.roll == 77.5 * 0.125);
  }
}

TEST_CASE("the wanted force sums each gain times its signal, in both arithmetics") {
  const CornerGains k{-2.0, 3.0, -4.0, 5.0, -6.0, 0.5, -0.25};
  const NetMoments net{-182.0, 77.5};
  // -2 (1.5) + 3 (-0.5) - 4 (0.25) + 5 (0.125) - 6 (2) + 0.5 (-182) - 0.25 (77.5)
  const double expected = -3.0 - 1.5 - 1.0 + 0.625 - 12.0 - 91.0 - 19.375;
  CHECK(wanted_force_N<false>(k, 1.5, -0.5, 0.25, 0.125, 2.0, net) == expected);
  CHECK(wanted_force_N<true>(k, 1.5, -0.5, 0.25, 0.125, 2.0, net) == expected);
  // The body at a corner: z - x theta + y phi.
  CHECK(body_at_corner<false>(-3.0, 1.0, 0.5, 0.25, 0.125) == 0.5 + 0.75 + 0.125);
  CHECK(body_at_corner<true>(-3.0, 1.0, 0.5, 0.25, 0.125) == 0.5 + 0.75 + 0.125);
}

TEST_CASE("one RK4 step of y' = lambda y is the fourth-order Taylor polynomial") {
  // With k1..k4 of y' = lambda y from y = 1: y1 = 1 + z + z^2/2 + z^3/6 + z^4/24, z = lambda h.
  const double lambda = -3.0, h = 0.1, z = lambda * h;
  auto step = [&](auto fused) {
    constexpr bool kFused = decltype(fused)::value;
    const double y0 = 1.0;
    const double k1 = lambda * y0;
    const double k2 = lambda * stage_value<kFused>(y0, k1, h / 2);
    const double k3 = lambda * stage_value<kFused>(y0, k2, h / 2);
    const double k4 = lambda * stage_value<kFused>(y0, k3, h);
    return rk4_end<kFused>(y0, rk4_sum<kFused>(rk4_sum<kFused>(k1, k2), k3), k4, h);
  };
  const double taylor = 1.0 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24;
  CHECK(step(std::false_type{}) == Approx(taylor).epsilon(1e-14));
  CHECK(step(std::true_type{}) == Approx(taylor).epsilon(1e-14));
  CHECK(valve_rate(0.75, 0.25, 1.0 / 0.015) == 0.5 / 0.015);
}

TEST_CASE("the isothermal gas law is K / (V - n b) - a n^2 / V^2 in both arithmetics") {
  const double K = 8.314 * 293.15 * 3.2, nb = 3.2 * 3.05e-5, an2 = 0.084 * 3.2 * 3.2;
  for (const double V : {0.022, 0.01, 0.002}) {
    const double closed = K / (V - nb) - an2 / (V * V);
    CHECK(strut_law::gas_pressure_Pa<true>(V, nb, 0.0, an2, K, 1.0) == Approx(closed).epsilon(1e-14));
    const strut_law::GasLawFraction fused = strut_law::isothermal_gas_law<true>(V, nb, nb, K, an2);
    CHECK(fused.numerator / fused.denominator == Approx(closed).epsilon(1e-14));
    // The polytropic branch at gamma = 1 is the same law.
    CHECK(strut_law::gas_pressure_Pa<false>(V, nb, 0.0, an2, K, 1.0) == Approx(closed).epsilon(1e-14));
  }
  // Past the lock the volume is held at n b + V_min: finite, and what the lock test flags.
  const double held = strut_law::gas_pressure_Pa<true>(0.5 * nb, nb, 1e-9, an2, K, 1.0);
  CHECK(std::isfinite(held));
  CHECK(held == Approx(K / 1e-9 - an2 / ((nb + 1e-9) * (nb + 1e-9))).epsilon(1e-9));
  // V = V0 - A1 s; locked at or below n b.
  CHECK(strut_law::gas_volume_m3(0.02, 0.05, 0.3) == Approx(0.005).epsilon(1e-14));
  CHECK(strut_law::gas_volume_m3<true>(0.02, 0.05, 0.3) == Approx(0.005).epsilon(1e-14));
  CHECK(strut_law::gas_locked(0.005, 0.005));
  CHECK_FALSE(strut_law::gas_locked(0.005, 0.0049));
}

TEST_CASE("the metric sums add one sample as docs/model.md 7 reads, in both arithmetics") {
  auto corner = [](auto fused) {
    constexpr bool kFused = decltype(fused)::value;
    double travel2 = 1.0, tyre2 = 2.0, max_use = 0.25, min_use = 0.75, energy = 10.0;
    // stroke 0.25 (static 0.125), tyre 1.5 times its static load 2^17 N, s_max 0.5, F_d
    // 2000 N at 0.5 m/s for 1 ms.
    add_corner_sample<kFused>(0.25, 0.125, 196608.0, 131072.0, 1.0 / 131072.0, 1.0 / 0.5, 2000.0, 0.5, 0.001,
                              travel2, tyre2, max_use, min_use, energy);
    CHECK(travel2 == 1.0 + 0.015625);
    CHECK(tyre2 == 2.0 + 0.25);
    CHECK(max_use == 0.5);
    CHECK(min_use == 0.5);
    CHECK(energy == Approx(10.0 + 1.0).epsilon(1e-15));
  };
  corner(std::false_type{});
  corner(std::true_type{});
  auto body = [](auto fused) {
    constexpr bool kFused = decltype(fused)::value;
    double h2 = 0, p2 = 0, r2 = 0, ph = 0.5, pp = 0.5, pr = 0.5, w2 = 0, w4 = 0;
    add_body_sample<kFused>(-2.0, 0.25, -1.0, 0.5, 0.001, {h2, p2, r2, ph, pp, pr, w2, w4});
    CHECK(h2 == 4.0);
    CHECK(p2 == 0.0625);
    CHECK(r2 == 1.0);
    CHECK(ph == 2.0);
    CHECK(pp == 0.5);
    CHECK(pr == 1.0);
    CHECK(w2 == 0.25);
    CHECK(w4 == Approx(0.0625 * 0.001).epsilon(1e-15));
  };
  body(std::false_type{});
  body(std::true_type{});
  CHECK(in_stop(0.51, 0.5));
  CHECK(in_stop(-0.01, 0.5));
  CHECK_FALSE(in_stop(0.5, 0.5));
}

TEST_CASE("the Wk filter's fused step matches its plain one and the standard's gain") {
  // A 4 Hz sine through the filter at 1 ms: both arithmetics settle to |Wk(4 Hz)| = 0.967
  // (docs/model.md 7) and stay within round-off of each other.
  const WkFilter wk(1e-3);
  WkFilter::State plain{}, fused{};
  double peak_plain = 0, peak_fused = 0, worst = 0;
  for (int n = 0; n < 20000; ++n) {
    const double x = std::sin(2 * kPi * 4.0 * n * 1e-3);
    const double a = wk.step(x, plain);
    double b = x;
    for (int k = 0; k < 4; ++k) b = wk.sections[k].step<true>(b, fused[2 * k], fused[2 * k + 1]);
    worst = std::max(worst, std::abs(a - b));
    if (n >= 10000) {
      peak_plain = std::max(peak_plain, std::abs(a));
      peak_fused = std::max(peak_fused, std::abs(b));
    }
  }
  CHECK(worst <= 1e-12);
  CHECK(peak_plain == Approx(0.967).epsilon(0.01));
  CHECK(peak_fused == Approx(0.967).epsilon(0.01));
}
