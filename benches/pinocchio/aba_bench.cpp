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
#include "dh_model.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace pin = pinocchio;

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
