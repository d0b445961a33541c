// ADD, mixed SH-ADD and clipped-optimal LQ (docs/model.md 5.1-5.3): each law's command on
// hand-set states against its formula, and the LQ gain's Riccati solution against the
// same equation solved by the matrix sign function. (That the three simulation paths
// agree for these laws is test_batch_kernel.cpp's, through fixtures::kAllLaws.)
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "../core/src/control_law.hpp"
#include "../core/src/lane.hpp"
#include "../core/src/lane_maths.hpp"
#include "../core/src/lq_gain.hpp"
#include "hydroride/linear_model.hpp"
#include "sim_fixtures.hpp"

using namespace hydroride;
using namespace hydroride::detail;

namespace {

Lane prepared(ControlLaw law, double alpha_radps = 6.0) {
  ControllerParams p = fixtures::controller(law);
  p.sh_add_alpha_radps = alpha_radps;
  Lane lane = prepare_lane(fixtures::flat_scenario(1.0), {fixtures::reference_truck(), p});
  REQUIRE(lane.running);
  return lane;
}

// The commands of one control sample from a hand-set state: body velocities (z', theta',
// phi'), accelerations, and each strut's compression velocity; every command starts at
// `hold`.
std::array<double, kCorners> commands(const Lane& lane, const std::array<double, 3>& body_velocity,
                                      const std::array<double, 3>& body_acc,
                                      const std::array<double, kCorners>& velocity, double hold = 0.37) {
  LaneState s;
  for (int k = 0; k < 3; ++k) s.qd[k] = body_velocity[k];
  CornerForces f;
  f.velocity = velocity;
  const CornerRoad road{};
  std::array<double, kCorners> x_cmd;
  x_cmd.fill(hold);
  control(lane.config, s, f, Drive{}, body_acc, road, x_cmd);
  return x_cmd;
}

}  // namespace

TEST_CASE("ADD is hardest where -zs'' v > 0, softest elsewhere, and holds near v = 0") {
  const Lane lane = prepared(ControlLaw::add);
  const double hard = lane.config.strut[0].min_opening(), soft = 1.0;
  REQUIRE(hard < 0.5);
  // Heave acceleration +1 m/s^2 with the body moving down at 1 m/s: -zs'' v > 0 on the
  // struts in extension (v < 0). On/off skyhook would do the opposite here (-zs' v > 0 in
  // compression), so a law that read the velocity fails.
  const auto heave = commands(lane, {-1.0, 0, 0}, {1.0, 0, 0}, {0.2, -0.2, 0.2, -0.2});
  CHECK(heave == std::array<double, kCorners>{soft, hard, soft, hard});
  // Pitch acceleration +0.5 rad/s^2 (nose down): zs'' = -x_i theta'' is negative at the
  // front (x > 0) and positive at the rear, all struts in compression.
  const auto pitch = commands(lane, {0, 0, 0}, {0, 0.5, 0}, {0.2, 0.2, 0.2, 0.2});
  CHECK(pitch == std::array<double, kCorners>{hard, hard, soft, soft});
  // Roll acceleration +0.5 rad/s^2 (left up): zs'' = +y_i phi'' positive on the left.
  const auto roll = commands(lane, {0, 0, 0}, {0, 0, 0.5}, {-0.2, -0.2, -0.2, -0.2});
  CHECK(roll == std::array<double, kCorners>{hard, soft, hard, soft});
  // Below the hold velocity the valve keeps its last command.
  const double v_hold = lane.config.strut[0].hold_velocity_mps();
  const auto held = commands(lane, {0, 0, 0}, {1.0, 0, 0}, {0.5 * v_hold, -0.5 * v_hold, 0.2, -0.2});
  CHECK(held == std::array<double, kCorners>{0.37, 0.37, soft, hard});
}

TEST_CASE("SH-ADD follows skyhook's rule where zs''^2 <= alpha^2 zs'^2 and ADD's elsewhere") {
  const Lane lane = prepared(ControlLaw::sh_add, 6.0);
  const double hard = lane.config.strut[0].min_opening(), soft = 1.0;
  const std::array<double, kCorners> compression{0.2, 0.2, 0.2, 0.2};
  // zs' = 1 m/s up, zs'' = -3 m/s^2: |zs''| < alpha |zs'|, skyhook's rule: -zs' v < 0, soft
  // (ADD's would be hard).
  CHECK(commands(lane, {1.0, 0, 0}, {-3.0, 0, 0}, compression) == std::array<double, kCorners>{soft, soft, soft, soft});
  // On the boundary (zs''^2 = alpha^2 zs'^2 exactly) still skyhook.
  CHECK(commands(lane, {1.0, 0, 0}, {-6.0, 0, 0}, compression) == std::array<double, kCorners>{soft, soft, soft, soft});
  // zs'' = -9 m/s^2, above the band: ADD's rule, -zs'' v > 0, hard.
  CHECK(commands(lane, {1.0, 0, 0}, {-9.0, 0, 0}, compression) == std::array<double, kCorners>{hard, hard, hard, hard});
  // The selector is per corner: pitch rate theta' gives zs'_i = -x_i theta', so with
  // zs'' = -9 m/s^2 everywhere the front (x_0 = a) is in skyhook's band and the rear
  // (x_2 = -b, b < a) in ADD's when alpha b |theta'| < 9 <= alpha a |theta'|.
  const auto& x = lane.config.x;
  const double pitch_rate = -9.0 / (6.0 * std::sqrt(-x[0] * x[2]));  // between the two
  REQUIRE(-6.0 * x[0] * pitch_rate > 9.0);
  REQUIRE(6.0 * x[2] * pitch_rate < 9.0);
  // Front: skyhook, zs' = -a theta' > 0, -zs' v < 0, soft. Rear: ADD, -zs'' v > 0, hard.
  const auto mixed = commands(lane, {0, pitch_rate, 0}, {-9.0, 0, 0}, compression);
  CHECK(mixed == std::array<double, kCorners>{soft, soft, hard, hard});
}

TEST_CASE("clipped LQ asks for -K (q - S w, q' - S w') through the inverse valve map") {
  const Lane lane = prepared(ControlLaw::clipped_lq);
  const LaneConfig& c = lane.config;
  const LqProblem p = lq_problem(c);
  Eigen::MatrixXd riccati;
  REQUIRE(solve_riccati(p, riccati));
  const Eigen::MatrixXd k = lq_gain(p, riccati);
  // A hand state: heave, pitch, roll and wheel deviations and rates, road heights and rates.
  Eigen::VectorXd q(kDof), qd(kDof), w(kCorners), wd(kCorners);
  q << 0.003, -0.0006, 0.0009, 0.006, -0.003, 0.0045, 0.0015;
  qd << 0.03, 0.006, -0.009, 0.12, -0.06, 0.09, -0.03;
  w << 0.009, -0.006, 0.003, 0.0075;
  wd << 0.15, -0.09, 0.06, 0.03;
  Eigen::VectorXd x(2 * kDof);
  x << q - p.road_pose * w, qd - p.road_pose * wd;
  const Eigen::VectorXd force = -k * x;
  LaneState s;
  CornerRoad road;
  double qa[kDof], qda[kDof];
  for (int j = 0; j < kDof; ++j) s.q[j] = qa[j] = q[j], s.qd[j] = qda[j] = qd[j];
  for (int i = 0; i < kCorners; ++i) road.height[i] = w[i], road.rate[i] = wd[i];
  const FeedbackSignals signals = feedback_signals(qa, qda, road.height, road.rate);
  CornerForces f;
  // Velocities of the forces' signs at which the valve can give them (between its fully
  // open and its hardest force): an interior opening.
  for (int i = 0; i < kCorners; ++i) {
    const StrutModel& strut = c.strut[i];
    for (double v = 0.01; v < 2.0; v *= 1.1) {
      f.velocity[i] = force[i] > 0 ? v : -v;
      const double open = std::abs(strut.damper_force_N(f.velocity[i], 1.0));
      const double hardest = std::abs(strut.damper_force_N(f.velocity[i], strut.min_opening()));
      if (open < 0.8 * std::abs(force[i]) && std::abs(force[i]) < 0.8 * hardest) break;
    }
  }
  std::array<double, kCorners> x_cmd{0.37, 0.37, 0.37, 0.37};
  control(c, s, f, Drive{}, {0, 0, 0}, road, x_cmd);
  for (int i = 0; i < kCorners; ++i) {
    INFO("corner " << i << ": F* = " << force[i] << " N");
    // The law's folded gains against -K x (the left and right gains are each other's
    // mirror image, averaged: 1e-9 relative apart from K's own).
    const double wanted = state_feedback_force_N(c.gains.feedback[i], signals);
    CHECK(std::abs(wanted - force[i]) <= 1e-7 * std::abs(force[i]));
    CHECK(x_cmd[i] == c.strut[i].opening_for_force(wanted, f.velocity[i], 0.37));
    CHECK(x_cmd[i] > c.strut[i].min_opening());
    CHECK(x_cmd[i] < 1.0);
  }
  // The opposite velocities: the damper would have to push, so the valve opens fully.
  for (int i = 0; i < kCorners; ++i) f.velocity[i] = -f.velocity[i];
  control(c, s, f, Drive{}, {0, 0, 0}, road, x_cmd);
  CHECK(x_cmd == std::array<double, kCorners>{1.0, 1.0, 1.0, 1.0});
  // The road's static pose alone (q = S w, q' = S w') asks for no force.
  double pose[kDof], pose_rate[kDof];
  for (int j = 0; j < kDof; ++j) pose[j] = (p.road_pose * w)[j], pose_rate[j] = (p.road_pose * wd)[j];
  const FeedbackSignals at_rest = feedback_signals(pose, pose_rate, road.height, road.rate);
  for (int i = 0; i < kCorners; ++i)
    CHECK(std::abs(state_feedback_force_N(c.gains.feedback[i], at_rest)) <= 1e-9 * std::abs(force[i]));
}

namespace {

// The stabilising Riccati solution another way: the matrix sign function of the
// Hamiltonian H (Newton's iteration Z <- (c Z + (c Z)^-1) / 2 with determinant scaling
// c = |det Z|^(-1/n)), then P from [W12; W22 + I] P = -[W11 + I; W21], W = sign(H)
// (Roberts 1971), solved in the least-squares sense.
Eigen::MatrixXd riccati_by_sign_function(const LqProblem& p) {
  const Eigen::MatrixXd r_inv = p.r.inverse();
  const Eigen::MatrixXd a = p.a - p.b * r_inv * p.n.transpose();
  const Eigen::MatrixXd q = p.q - p.n * r_inv * p.n.transpose();
  const int n = int(a.rows());
  Eigen::MatrixXd z(2 * n, 2 * n);
  z << a, -p.b * r_inv * p.b.transpose(), -q, -a.transpose();
  for (int k = 0; k < 100; ++k) {
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(z);
    const double log_det = lu.matrixLU().diagonal().array().abs().log().sum();
    const double c = std::exp(-log_det / (2 * n));
    const Eigen::MatrixXd next = 0.5 * (c * z + lu.inverse() / c);
    const double change = (next - z).norm() / next.norm();
    z = next;
    if (change < 1e-14) break;
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(2 * n, n), rhs(2 * n, n);
  lhs << z.topRightCorner(n, n), z.bottomRightCorner(n, n) + identity;
  rhs << -(z.topLeftCorner(n, n) + identity), -z.bottomLeftCorner(n, n);
  const Eigen::MatrixXd solution = lhs.colPivHouseholderQr().solve(rhs);
  return 0.5 * (solution + solution.transpose());
}

}  // namespace

TEST_CASE("the LQ gain's Riccati solution is the matrix sign function's, and it stabilises") {
  for (const char* load : {"loaded", "empty"}) {
    INFO(load);
    ControllerParams law = fixtures::controller(ControlLaw::clipped_lq);
    Scenario scenario = fixtures::flat_scenario(1.0);
    scenario.load_case = load;
    const Lane lane = prepare_lane(scenario, {fixtures::reference_truck(), law});
    REQUIRE(lane.running);
    const LqProblem p = lq_problem(lane.config);
    Eigen::MatrixXd hamiltonian_p;
    REQUIRE(solve_riccati(p, hamiltonian_p));
    const Eigen::MatrixXd sign_p = riccati_by_sign_function(p);
    const double difference = (hamiltonian_p - sign_p).norm() / sign_p.norm();
    INFO("relative difference " << difference);
    CHECK(difference <= 1e-8);
    const Eigen::MatrixXd k = lq_gain(p, hamiltonian_p), k_sign = lq_gain(p, sign_p);
    CHECK((k - k_sign).norm() <= 1e-8 * k_sign.norm());
    // The residual of the equation itself, against the size of its terms.
    const Eigen::MatrixXd cross = hamiltonian_p * p.b + p.n;
    const Eigen::MatrixXd residual = p.a.transpose() * hamiltonian_p + hamiltonian_p * p.a -
                                     cross * p.r.inverse() * cross.transpose() + p.q;
    CHECK(residual.norm() <= 1e-8 * (p.a.transpose() * hamiltonian_p).norm());
    // P positive definite, and the closed loop A - B K stable.
    CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(hamiltonian_p).eigenvalues().minCoeff() > 0.0);
    const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(p.a - p.b * k).eigenvalues();
    CHECK(poles.real().maxCoeff() < 0.0);
  }
}

TEST_CASE("clipped LQ's linear form is the design's closed loop, with the passive static pose") {
  const Candidate candidate{fixtures::reference_truck(), fixtures::controller(ControlLaw::clipped_lq)};
  const LinearTruck truck = linear_truck(candidate, "loaded");
  REQUIRE(truck.feasible);
  const LinearSystem system = assemble_linear_system(truck, {});
  const Lane lane = prepared(ControlLaw::clipped_lq);
  const LqProblem p = lq_problem(lane.config);
  Eigen::MatrixXd riccati;
  REQUIRE(solve_riccati(p, riccati));
  const Eigen::MatrixXd closed = p.a - p.b * lq_gain(p, riccati);
  Eigen::MatrixXd assembled = Eigen::MatrixXd::Zero(2 * kDof, 2 * kDof);
  const Eigen::MatrixXd inv_mass = system.mass.inverse();
  assembled.topRightCorner(kDof, kDof).setIdentity();
  assembled.bottomLeftCorner(kDof, kDof) = -inv_mass * system.stiffness;
  assembled.bottomRightCorner(kDof, kDof) = -inv_mass * system.damping;
  CHECK((assembled - closed).norm() <= 1e-7 * closed.norm());
  // At rest on road heights w the law asks for nothing at q = S w, so the closed loop's
  // static pose is the passive one: K_cl S = K_r,cl.
  const Eigen::MatrixXd pose = Eigen::MatrixXd(system.stiffness) * p.road_pose;
  CHECK((pose - Eigen::MatrixXd(system.road_stiffness)).norm() <= 1e-7 * Eigen::MatrixXd(system.road_stiffness).norm());
}
