// The control laws (docs/model.md 5): a candidate's law reduced to per-corner gains, and the
// valve commands of one control sample through StrutModel's inverse valve map.
#include "control_law.hpp"

#include <algorithm>

#include "hydroride/strut_law.hpp"
#include "lane_maths.hpp"
#include "lq_gain.hpp"

namespace hydroride::detail {

// A body moment M is realised with no net vertical force: pitch -M / (2L) on each front
// strut and +M / (2L) on each rear strut, roll +-M w_axle / t_axle on the left / right
// strut of each axle.
ControlGains control_gains(const LaneConfig& c) {
  const ControllerParams& p = c.control;
  ControlGains g;
  if (p.law == ControlLaw::passive) g.mode = ControlGains::fixed_opening;
  if (p.law == ControlLaw::skyhook_onoff) g.mode = ControlGains::on_off;
  if (p.law == ControlLaw::add) g.mode = ControlGains::acceleration_on_off;
  if (p.law == ControlLaw::sh_add) g.mode = ControlGains::mixed_on_off;
  g.mix_alpha_radps = p.sh_add_alpha_radps;
  if (p.law == ControlLaw::clipped_lq) {
    g.mode = ControlGains::state_feedback;
    g.solved = lq_feedback_gains(c, g.feedback);
  }
  for (int i = 0; i < kCorners; ++i) {
    g.opening[i] = std::clamp(p.passive_opening, c.strut[i].min_opening(), 1.0);
    const double pitch_share = (corner_axle(i) == Axle::front ? -1.0 : 1.0) / (2.0 * c.wheelbase_m);
    const double roll_share = (corner_is_left(i) ? 1.0 : -1.0) * c.axle_weight[i] / c.strut_spacing[i];
    switch (p.law) {
      case ControlLaw::skyhook:
        g.body[i] = -c.c_sky[i];
        break;
      case ControlLaw::groundhook:
        g.wheel[i] = c.c_gnd[i];
        break;
      case ControlLaw::hybrid:
        g.body[i] = -p.hybrid_alpha * c.c_sky[i];
        g.wheel[i] = (1.0 - p.hybrid_alpha) * c.c_gnd[i];
        break;
      case ControlLaw::modal_skyhook:
        g.heave[i] = -c.c_heave * c.axle_weight[i] / 2.0;
        g.pitch[i] = -c.c_pitch * pitch_share;
        g.roll[i] = -c.c_roll * roll_share;
        break;
      case ControlLaw::compensated_skyhook:
        g.body[i] = -c.c_sky[i];
        g.net_pitch[i] = -p.k_pitch * pitch_share;  // M_c = -k M_net
        g.net_roll[i] = -p.k_roll * roll_share;
        break;
      case ControlLaw::passive:
      case ControlLaw::skyhook_onoff:
      case ControlLaw::add:
      case ControlLaw::sh_add:
      case ControlLaw::clipped_lq:
        break;
    }
  }
  return g;
}

void control(const LaneConfig& c, const LaneState& s, const CornerForces& f, const Drive& drive,
             const std::array<double, 3>& body_acc, const CornerRoad& road,
             std::array<double, kCorners>& x_cmd) {
  double x[kCorners], y[kCorners], spring_dev[kCorners];
  for (int i = 0; i < kCorners; ++i) {
    x[i] = c.x[i];
    y[i] = c.y[i];
    spring_dev[i] = f.spring_dev[i];
  }
  const NetMoments net = net_moments<false>(x, y, spring_dev, c.sprung_h_pitch, c.sprung_h_roll,
                                            c.weight_h_pitch, c.weight_h_roll, s.q[1], s.q[2],
                                            drive.ax_mps2, drive.ay_mps2);
  const ControlGains& g = c.gains;
  FeedbackSignals signals{};
  if (g.mode == ControlGains::state_feedback) {
    double q[kDof], qd[kDof];
    for (int k = 0; k < kDof; ++k) {
      q[k] = s.q[k];
      qd[k] = s.qd[k];
    }
    signals = feedback_signals(q, qd, road.height, road.rate);
  }
  for (int i = 0; i < kCorners; ++i) {
    const double zsd = body_at_corner<false>(c.x[i], c.y[i], s.qd[0], s.qd[1], s.qd[2]);
    const double v = f.velocity[i];
    const StrutModel& strut = c.strut[i];
    if (g.mode == ControlGains::fixed_opening) {
      x_cmd[i] = g.opening[i];
    } else if (g.mode == ControlGains::on_off || g.mode == ControlGains::acceleration_on_off ||
               g.mode == ControlGains::mixed_on_off) {
      const double zsdd = body_at_corner<false>(c.x[i], c.y[i], body_acc[0], body_acc[1], body_acc[2]);
      const double signal = switch_signal(g.mode, zsd, zsdd, g.mix_alpha_radps);
      x_cmd[i] = strut_law::onoff_opening(signal, v, x_cmd[i], strut.hold_velocity_mps(), strut.min_opening());
    } else if (g.mode == ControlGains::state_feedback) {
      x_cmd[i] = strut.opening_for_force(state_feedback_force_N(g.feedback[i], signals), v, x_cmd[i]);
    } else {
      const CornerGains k{g.body[i], g.wheel[i], g.heave[i], g.pitch[i], g.roll[i], g.net_pitch[i], g.net_roll[i]};
      const double wanted = wanted_force_N<false>(k, zsd, s.qd[3 + i], s.qd[0], s.qd[1], s.qd[2], net);
      x_cmd[i] = strut.opening_for_force(wanted, v, x_cmd[i]);
    }
  }
}

}  // namespace hydroride::detail
