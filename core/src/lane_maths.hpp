// The per-lane formulas both simulation paths evaluate, each written once: the body's
// velocity at a corner, its accelerations from the strut forces (docs/model.md 2), the
// compensation's unbalanced moments and the wanted force of the control laws (docs/model.md 5),
// the valve's lag and the RK4 step (docs/model.md 6).
// The batched kernel (batch_kernel.hpp, block_metrics.hpp) and the reference loop
// (reference_simulator.cpp, control_law.cpp) both call these. The other per-lane formulas
// live with their model: the strut's forces and its lock test in strut_law.hpp, the Wk
// filter's step in iso2631.hpp (Biquad::step), the drive and the road under the corners at
// a stage in step_inputs.hpp.
//
// Two arithmetics, chosen by the template flag kFused, and kept as each path has always
// had them so that no number moves: the kernel (kFused = true) fuses the products that feed
// a sum with std::fma (correctly rounded, so the same bits scalar or in any vector width)
// and in places sums in another order; the reference loop and StrutModel (kFused = false)
// round every product and add left to right. Where the two differ in more than the fusion
// the function says so. The two agree to round-off (tests/test_batch_kernel.cpp: 1e-12
// relative), never bit for bit. Everything here is inline, allocation-free and never
// throws: the kernel's inner loops inline it.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>

#include "hydroride/vehicle.hpp"

#include "kernel_isa.hpp"
#include "lane.hpp"

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

// a b + c: fused (one rounding) or plain (two).
template <bool kFused>
[[gnu::always_inline]] inline double multiply_add(double a, double b, double c) {
  if constexpr (kFused) {
    return std::fma(a, b, c);
  } else {
    return a * b + c;
  }
}

// A body quantity at a corner (x_i forward, y_i left of the CG): z - x_i theta + y_i phi for
// the heights, z' - x_i theta' + y_i phi' for the velocities, in two parts so the kernel
// can share the axle's part between its two corners (both sit at the same x).
template <bool kFused>
[[gnu::always_inline]] inline double at_axle(double x_m, double heave, double pitch) {
  return multiply_add<kFused>(-x_m, pitch, heave);
}
template <bool kFused>
[[gnu::always_inline]] inline double at_corner(double y_m, double roll, double axle_value) {
  return multiply_add<kFused>(y_m, roll, axle_value);
}
template <bool kFused>
[[gnu::always_inline]] inline double body_at_corner(double x_m, double y_m, double heave, double pitch,
                                                    double roll) {
  return at_corner<kFused>(y_m, roll, at_axle<kFused>(x_m, heave, pitch));
}

// The tyre's force (docs/model.md 2): k (h - zu) + c (h' - zu') + F_static, and it cannot
// pull (>= 0), as the absolute force and its deviation from F_static. The kernel fuses the
// damping product into the deviation and floors that at -F_static (`neg_static_N`, which
// the kernel negates in place, exactly); the reference adds F_static first, floors the
// absolute force at 0 and takes the deviation back off it.
struct TyreForce {
  double absolute_N, deviation_N;
};
template <bool kFused>
[[gnu::always_inline]] inline TyreForce tyre_force(double stiffness_Npm, double damping_Nspm, double static_N,
                                                   double neg_static_N, double deflection_m,
                                                   double deflection_rate_mps) {
  if constexpr (kFused) {
    const double deviation =
        std::max(neg_static_N, std::fma(damping_Nspm, deflection_rate_mps, stiffness_Npm * deflection_m));
    return {deviation + static_N, deviation};
  } else {
    const double absolute =
        std::max(0.0, static_N + stiffness_Npm * deflection_m + damping_Nspm * deflection_rate_mps);
    return {absolute, absolute - static_N};
  }
}

// A wheel's acceleration from its tyre's and strut's force deviations: (dF_tyre - dF_strut) / m_u,
// the static forces balancing (docs/model.md 2).
[[gnu::always_inline]] inline double wheel_acceleration(double tyre_dev_N, double strut_dev_N, double inv_unsprung) {
  return (tyre_dev_N - strut_dev_N) * inv_unsprung;
}

// The body's accelerations (docs/model.md 2) from the four strut force deviations dF_i:
//   m_s z''        = sum dF_i
//   I_y theta''    = -sum x_i dF_i - m_s h_p a_x + m_s g h_p theta
//   I_x phi''      =  sum y_i dF_i + m_s h_r a_y + m_s g h_r phi
// with the masses and inertias as inverses and m_s h, m_s g h premultiplied.
// The kernel sums the forces in pairs, ((dF_0 + dF_1) + (dF_2 + dF_3)), and adds the
// moments' terms in the order gravity(manoeuvre(springs)); the reference adds left to
// right. Both keep sum y_i dF_i unfused, so equal left and right forces cancel exactly
// (no roll on a symmetric road).
struct BodyAccelerations {
  double heave, pitch, roll;
};
template <bool kFused>
[[gnu::always_inline]] inline BodyAccelerations body_accelerations(
    const double (&x)[kCorners], const double (&y)[kCorners], const double (&dev)[kCorners],
    double inv_sprung, double inv_pitch_inertia, double inv_roll_inertia, double sprung_h_pitch,
    double sprung_h_roll, double weight_h_pitch, double weight_h_roll, double pitch, double roll,
    double ax_mps2, double ay_mps2) {
  if constexpr (kFused) {
    const double sum_f = (dev[0] + dev[1]) + (dev[2] + dev[3]);
    const double sum_xf =
        std::fma(x[3], dev[3], std::fma(x[2], dev[2], std::fma(x[1], dev[1], x[0] * dev[0])));
    const double sum_yf = (y[0] * dev[0] + y[1] * dev[1]) + (y[2] * dev[2] + y[3] * dev[3]);
    const double pitch_moment = std::fma(weight_h_pitch, pitch, std::fma(-sprung_h_pitch, ax_mps2, -sum_xf));
    const double roll_moment = std::fma(weight_h_roll, roll, std::fma(sprung_h_roll, ay_mps2, sum_yf));
    return {sum_f * inv_sprung, pitch_moment * inv_pitch_inertia, roll_moment * inv_roll_inertia};
  } else {
    double sum_f = 0, sum_xf = 0, sum_yf = 0;
    for (int i = 0; i < kCorners; ++i) {
      sum_f += dev[i];
      sum_xf += x[i] * dev[i];
      sum_yf += y[i] * dev[i];
    }
    const double pitch_moment = -sum_xf - sprung_h_pitch * ax_mps2 + weight_h_pitch * pitch;
    const double roll_moment = sum_yf + sprung_h_roll * ay_mps2 + weight_h_roll * roll;
    return {sum_f * inv_sprung, pitch_moment * inv_pitch_inertia, roll_moment * inv_roll_inertia};
  }
}

// The torque compensation's unbalanced body moments (docs/model.md 5):
//   M_net,y = -m_s h_p a_x + m_s g h_p theta - sum x_i dFs_i
//   M_net,x =  m_s h_r a_y + m_s g h_r phi   + sum y_i dFs_i
// from the spring (gas + stop) force deviations dFs_i at the control sample; the damper
// forces stay out (docs/model.md 5 [fix]). Both paths keep sum y_i dFs_i unfused (left and right
// cancel exactly); the kernel fuses the pitch sum and adds the terms in the order
// gravity(manoeuvre(springs)), the reference left to right as written above.
struct NetMoments {
  double pitch_Nm, roll_Nm;
};
template <bool kFused>
[[gnu::always_inline]] inline NetMoments net_moments(const double (&x)[kCorners], const double (&y)[kCorners],
                                                     const double (&spring_dev)[kCorners],
                                                     double sprung_h_pitch, double sprung_h_roll,
                                                     double weight_h_pitch, double weight_h_roll,
                                                     double pitch, double roll, double ax_mps2,
                                                     double ay_mps2) {
  double spring_pitch = 0, spring_roll = 0;
  for (int i = 0; i < kCorners; ++i) {
    spring_pitch = multiply_add<kFused>(-x[i], spring_dev[i], spring_pitch);
    spring_roll += y[i] * spring_dev[i];
  }
  if constexpr (kFused) {
    return {std::fma(weight_h_pitch, pitch, std::fma(-sprung_h_pitch, ax_mps2, spring_pitch)),
            std::fma(weight_h_roll, roll, std::fma(sprung_h_roll, ay_mps2, spring_roll))};
  } else {
    return {-sprung_h_pitch * ax_mps2 + weight_h_pitch * pitch + spring_pitch,
            sprung_h_roll * ay_mps2 + weight_h_roll * roll + spring_roll};
  }
}

// The wanted force of a corner (docs/model.md 5) from its gains (ControlGains):
//   F*_i = k_body zs'_i + k_wheel zu'_i + k_heave z' + k_pitch theta' + k_roll phi'
//          + k_net_pitch M_net,y + k_net_roll M_net,x
// summed in this order by both paths (the kernel fuses each product into the sum).
struct CornerGains {
  double body, wheel, heave, pitch, roll, net_pitch, net_roll;
};
template <bool kFused>
[[gnu::always_inline]] inline double wanted_force_N(const CornerGains& k, double body_velocity,
                                                    double wheel_velocity, double heave_rate,
                                                    double pitch_rate, double roll_rate,
                                                    const NetMoments& net) {
  double force = k.body * body_velocity;
  force = multiply_add<kFused>(k.wheel, wheel_velocity, force);
  force = multiply_add<kFused>(k.heave, heave_rate, force);
  force = multiply_add<kFused>(k.pitch, pitch_rate, force);
  force = multiply_add<kFused>(k.roll, roll_rate, force);
  force = multiply_add<kFused>(k.net_pitch, net.pitch_Nm, force);
  return multiply_add<kFused>(k.net_roll, net.roll_Nm, force);
}

// The signal whose sign the switching laws read (docs/model.md 5.1, 5.2): the valve is at its
// hardest when -signal v > 0 (strut_law::onoff_opening()). On/off skyhook reads the body's
// velocity at the corner zs', ADD its acceleration zs''; mixed SH-ADD reads zs' where
// zs''^2 <= alpha^2 zs'^2 (below the crossing frequency alpha, where skyhook is the better
// filter) and zs'' above it. The same plain arithmetic in both paths.
[[gnu::always_inline]] inline double switch_signal(int mode, double body_velocity, double body_acceleration,
                                                   double alpha_radps) {
  if (mode == ControlGains::acceleration_on_off) return body_acceleration;
  if (mode == ControlGains::mixed_on_off) {
    const double scaled = alpha_radps * body_velocity;
    return body_acceleration * body_acceleration - scaled * scaled <= 0.0 ? body_velocity : body_acceleration;
  }
  return body_velocity;
}

// The clipped LQ law's wanted force of a corner (docs/model.md 5.3): sum_k G_k s_k over the
// signals s = (q, q', w, w') (ControlGains::feedback, kFeedbackSignals of them), in plain
// arithmetic in both paths (its terms of either sign nearly cancel near rest, where a
// fused sum would part from the plain one by more than the other laws' round-off). The
// two wheels of an axle (and their roads) are added as a pair before joining the sum, so
// a mirror-symmetric gain (lq_gain.cpp) gives the left and right struts the same force to
// the bit on a state symmetric about the truck's centre plane: no roll on a symmetric road.
struct FeedbackSignals {
  double s[kFeedbackSignals];
};
[[gnu::always_inline]] inline FeedbackSignals feedback_signals(const double (&q)[kDof], const double (&qd)[kDof],
                                                               const double (&height)[kCorners],
                                                               const double (&rate)[kCorners]) {
  FeedbackSignals f;
  for (int k = 0; k < kDof; ++k) {
    f.s[k] = q[k];
    f.s[kDof + k] = qd[k];
  }
  for (int i = 0; i < kCorners; ++i) {
    f.s[2 * kDof + i] = height[i];
    f.s[2 * kDof + kCorners + i] = rate[i];
  }
  return f;
}
[[gnu::always_inline]] inline double state_feedback_force_N(const std::array<double, kFeedbackSignals>& gains,
                                                            const FeedbackSignals& signals) {
  double force = 0.0;
  for (int k = 0; k < kFeedbackSignals;) {
    // q and q' open with z, theta, phi; every other signal is one of a left-right pair.
    const int in_block = k < 2 * kDof ? k % kDof : kCorners;
    if (in_block < 3) {
      force += gains[k] * signals.s[k];
      k += 1;
    } else {
      force += gains[k] * signals.s[k] + gains[k + 1] * signals.s[k + 1];
      k += 2;
    }
  }
  return force;
}

// The valve's first-order lag (docs/model.md 3.2, 6): x_e' = (x_cmd - x_e) / tau, with 1 / tau
// premultiplied. The same arithmetic in both paths.
[[gnu::always_inline]] inline double valve_rate(double command, double opening, double inv_tau) {
  return (command - opening) * inv_tau;
}

// Classical RK4 (docs/model.md 6), element by element: a stage's state base + h k, the running
// sum k1 + 2 k2 (+ 2 k3), and the step's end base + dt/6 (sum + k4). Both paths add in this
// order; the kernel fuses each product.
template <bool kFused>
[[gnu::always_inline]] inline double stage_value(double base, double rate, double h) {
  return multiply_add<kFused>(h, rate, base);
}
template <bool kFused>
[[gnu::always_inline]] inline double rk4_sum(double sum, double rate) {
  return multiply_add<kFused>(2.0, rate, sum);
}
template <bool kFused>
[[gnu::always_inline]] inline double rk4_end(double base, double sum, double k4, double dt) {
  return multiply_add<kFused>(dt / 6, sum + k4, base);
}

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
