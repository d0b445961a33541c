// The batched kernel's memory layout: a block's W lanes as structure-of-arrays (one
// array of W doubles per quantity, per corner), so each loop over the lanes is plain
// arithmetic the compiler vectorises, and the packing of a prepared lane's coefficients
// into its column. Header-only templates; nothing here allocates or throws.
#pragma once

#include <cstddef>

#include "hydroride/constants.hpp"
#include "lane.hpp"

#include "kernel_isa.hpp"

namespace hydroride::detail {
inline namespace HYDRORIDE_KERNEL_ISA {

// True when a lane's struts are all of the common kind the vectorised path covers (van der
// Waals gas, isothermal, square-law orifices, no seal friction); any other strut runs
// through StrutModel's methods, lane by lane, in blocks of its own.
inline bool fast_struts(const LaneConfig& c) {
  for (const auto& strut : c.strut) {
    const StrutCoefficients k = strut.coefficients();
    if (k.type != StrutType::hydropneumatic || k.gas_exponent != 1.0 || k.flow_exponent != 2.0 ||
        k.friction_N != 0.0)
      return false;
  }
  return true;
}

// Every lane array starts on a cache line: a block's loops load a whole vector register
// of lanes at a time, and a load that straddles two lines costs two. (A block kernel
// whose arrays the heap happened to place off a line ran 20% slower.)
inline constexpr std::size_t kLaneAlignment = 64;

// A block's coefficients, lane by lane.
template <int W>
struct alignas(kLaneAlignment) BlockArrays {
  using Lanes = double[W];
  using CornerLanes = double[kCorners][W];
  // Body and corners; the x of an axle once, not once a corner (two arrays fewer for the
  // step to read).
  double axle_x[2][W];  // the front and the rear axle's x (both corners of an axle share it)
  CornerLanes y, inv_unsprung, tyre_k, tyre_c, tyre_static, strut_static, inv_tau;
  Lanes inv_sprung, inv_pitch, inv_roll, sprung_h_pitch, sprung_h_roll, weight_h_pitch, weight_h_roll;
  // Strut coefficients (fast kind), premultiplied as strut_law::gas_and_orifice() takes them.
  CornerLanes s_static, s_max, piston_area, volume0, co_volume, lock_volume, gas_A1, attraction_A1,
      gas_offset;
  CornerLanes annulus, half_rho_A2, orifice_coeff, fixed_area, check_area, compression_area,
      valve_area, inv_valve_area, min_opening, relief, laminar;
  CornerLanes inv_tyre_static, inv_s_max;
  CornerLanes stop_k, stop_c, hold_velocity;
  // Control gains (see ControlGains); the mode as a number so a select can use it.
  Lanes mode;
  CornerLanes opening, k_body, k_wheel, k_heave, k_pitch, k_roll, k_net_pitch, k_net_roll;

  // Puts a prepared lane's coefficients in column l.
  void pack(int l, const LaneConfig& c) {
    for (int i = 0; i < kCorners; ++i) {
      y[i][l] = c.y[i];
      inv_unsprung[i][l] = c.inv_unsprung[i];
      tyre_k[i][l] = c.tyre_k[i];
      tyre_c[i][l] = c.tyre_c[i];
      tyre_static[i][l] = c.tyre_static_N[i];
      strut_static[i][l] = c.strut_static_N[i];
      inv_tau[i][l] = c.inv_valve_tau[i];
      const StrutCoefficients k = c.strut[i].coefficients();
      s_static[i][l] = k.static_stroke_m;
      s_max[i][l] = k.stroke_max_m;
      piston_area[i][l] = k.piston_area_m2;
      volume0[i][l] = k.volume0_m3;
      co_volume[i][l] = k.co_volume_m3;
      lock_volume[i][l] = k.co_volume_m3 + k.min_free_volume_m3;
      gas_A1[i][l] = k.gas_constant_K * k.piston_area_m2;
      attraction_A1[i][l] = k.attraction_Pa_m6 * k.piston_area_m2;
      // The atmosphere's push and the static force, taken off the gas force in one go.
      gas_offset[i][l] = kAtmosphere_Pa * k.piston_area_m2 + c.strut_static_N[i];
      annulus[i][l] = k.annulus_area_m2;
      half_rho_A2[i][l] = k.half_rho_A2;
      orifice_coeff[i][l] = k.half_rho_A2 * k.annulus_area_m2 * k.annulus_area_m2;
      fixed_area[i][l] = k.fixed_area_m2;
      check_area[i][l] = k.check_area_m2;
      compression_area[i][l] = k.fixed_area_m2 + k.check_area_m2;
      valve_area[i][l] = k.valve_full_area_m2;
      inv_valve_area[i][l] = 1.0 / k.valve_full_area_m2;
      inv_tyre_static[i][l] = c.inv_tyre_static[i];
      inv_s_max[i][l] = c.inv_stroke_max[i];
      min_opening[i][l] = k.min_opening;
      relief[i][l] = k.relief_force_N;
      laminar[i][l] = k.laminar_Nspm;
      stop_k[i][l] = k.stop_stiffness_Npm;
      stop_c[i][l] = k.stop_damping_Nspm;
      hold_velocity[i][l] = k.hold_velocity_mps;
      const ControlGains& g = c.gains;
      opening[i][l] = g.opening[i];
      k_body[i][l] = g.body[i];
      k_wheel[i][l] = g.wheel[i];
      k_heave[i][l] = g.heave[i];
      k_pitch[i][l] = g.pitch[i];
      k_roll[i][l] = g.roll[i];
      k_net_pitch[i][l] = g.net_pitch[i];
      k_net_roll[i][l] = g.net_roll[i];
    }
    for (int axle = 0; axle < 2; ++axle) axle_x[axle][l] = c.x[2 * axle];
    mode[l] = c.gains.mode;
    inv_sprung[l] = c.inv_sprung;
    inv_pitch[l] = c.inv_pitch_inertia;
    inv_roll[l] = c.inv_roll_inertia;
    sprung_h_pitch[l] = c.sprung_h_pitch;
    sprung_h_roll[l] = c.sprung_h_roll;
    weight_h_pitch[l] = c.weight_h_pitch;
    weight_h_roll[l] = c.weight_h_roll;
  }
};

template <int W>
struct alignas(kLaneAlignment) BlockState {
  double q[kDof][W], qd[kDof][W], xe[kCorners][W];
};

template <int W>
struct alignas(kLaneAlignment) BlockRate {
  double qd[kDof][W], qdd[kDof][W], xed[kCorners][W];
};

template <int W>
struct alignas(kLaneAlignment) BlockForces {
  double stroke[kCorners][W], velocity[kCorners][W], spring_dev[kCorners][W], damper[kCorners][W],
      tyre[kCorners][W], strut[kCorners][W];
  double locked[W];  // W > 1: 1 where some strut's gas is at its co-volume (strut_law::gas_locked)
};

}  // namespace HYDRORIDE_KERNEL_ISA
}  // namespace hydroride::detail
