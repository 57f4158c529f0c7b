// Pinocchio's ABA on a serial arm given as modified-DH rows, timed with the same scheme as
// `packaging dynamics-probe --time-rounds` (packaging/dynamics_probe.rs): median over rounds
// of the mean time per call, 100 sweeps over the same states per round.
//
// aba_bench MODEL STATES ROUNDS
//   MODEL: N rows `alpha a d theta_offset mass cx cy cz Ixx Iyy Izz Ixy Ixz Iyz`
//          then `gx gy gz` (as `packaging dynamics-probe --write-model` writes it);
//   STATES: CSV rows q[N], qd[N], tau[N], qdd[N] (a header line allowed).
// Prints `ns_local ns_world max_abs_difference_between_the_two` on one line.
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>

#include "bench_common.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pin = pinocchio;

static pin::Model read_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::vector<double> r;
    double x;
    while (s >> x) r.push_back(x);
    if (!r.empty()) rows.push_back(r);
  }
  if (rows.size() < 2 || rows.back().size() != 3) throw std::runtime_error("bad model file");
  pin::Model model;
  pin::JointIndex parent = 0;
  for (size_t i = 0; i + 1 < rows.size(); ++i) {
    const auto& r = rows[i];
    if (r.size() != 14) throw std::runtime_error("model row needs 14 numbers");
    // Modified DH: Rot_x(alpha) Trans_x(a) Rot_z(theta_offset) Trans_z(d), joint about z.
    const pin::SE3 placement =
        pin::SE3(Eigen::AngleAxisd(r[0], Eigen::Vector3d::UnitX()).toRotationMatrix(),
                 Eigen::Vector3d(r[1], 0, 0)) *
        pin::SE3(Eigen::AngleAxisd(r[3], Eigen::Vector3d::UnitZ()).toRotationMatrix(),
                 Eigen::Vector3d(0, 0, r[2]));
    parent = model.addJoint(parent, pin::JointModelRZ(), placement, "joint" + std::to_string(i + 1));
    Eigen::Matrix3d inertia;
    inertia << r[8], r[11], r[12], r[11], r[9], r[13], r[12], r[13], r[10];
    model.appendBodyToJoint(parent, pin::Inertia(r[4], Eigen::Vector3d(r[5], r[6], r[7]), inertia));
  }
  model.gravity.linear(Eigen::Vector3d(rows.back()[0], rows.back()[1], rows.back()[2]));
  return model;
}

int main(int argc, char** argv) {
  if (argc != 4) {
    std::cerr << "usage: aba_bench MODEL STATES ROUNDS\n";
    return 2;
  }
  const pin::Model model = read_model(argv[1]);
  const auto states = read_states(argv[2], model.nv);
  const int rounds = std::stoi(argv[3]);
  pin::Data data(model);
  double sink = 0;
  double diff = 0;
  for (const auto& s : states) {
    const Eigen::VectorXd a = pin::aba(model, data, s.q, s.qd, s.tau, pin::Convention::LOCAL);
    const Eigen::VectorXd b = pin::aba(model, data, s.q, s.qd, s.tau, pin::Convention::WORLD);
    diff = std::max(diff, (a - b).cwiseAbs().maxCoeff());
  }
  const size_t per_round = 100 * states.size();
  auto sweep = [&](pin::Convention c) {
    for (int k = 0; k < 100; ++k)
      for (const auto& s : states) sink += pin::aba(model, data, s.q, s.qd, s.tau, c)[0];
  };
  const double local = median_ns(rounds, per_round, [&] { sweep(pin::Convention::LOCAL); });
  const double world = median_ns(rounds, per_round, [&] { sweep(pin::Convention::WORLD); });
  std::cout << local << " " << world << " " << diff << (sink == 12345.678 ? " " : "") << "\n";
  return 0;
}
