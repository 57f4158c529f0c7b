// Pinocchio's ABA on a robot read by Pinocchio's own URDF parser (pinocchio::urdf::buildModel,
// fixed base), timed with the scheme of `packaging tree-probe --time-rounds`
// (packaging/tree_probe.rs): median over rounds of the mean time per call, one sweep over the
// states per round.
//
// urdf_aba_bench URDF STATES ROUNDS GRAVITY ACCELERATIONS_OUT
//   STATES: CSV rows q[nv], v[nv], tau[nv], a[nv] (a header line allowed; joint order
//           model.names[1:], the order of the generated FMU's joints);
//   GRAVITY: magnitude along -z (the generated FMU's description carries it);
//   ACCELERATIONS_OUT: the ABA (Convention::LOCAL) of every state, one CSV row each, written
//           before the timing so that the caller checks the code it times.
// Prints `ns_local ns_world max_abs_difference_between_the_two` on one line. Refuses a model
// whose nq != nv (continuous joints: Pinocchio's q holds (cos, sin), the FMU's the angle).
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "bench_common.hpp"

#include <cstdio>
#include <iostream>

namespace pin = pinocchio;

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: urdf_aba_bench URDF STATES ROUNDS GRAVITY ACCELERATIONS_OUT\n";
    return 2;
  }
  try {
    pin::Model model;
    pin::urdf::buildModel(argv[1], model);
    if (model.nq != model.nv) {
      std::cerr << argv[1] << ": nq = " << model.nq << " != nv = " << model.nv
                << " (continuous or multi-dof joints); the states would not mean the same\n";
      return 1;
    }
    model.gravity.linear(Eigen::Vector3d(0, 0, -std::stod(argv[4])));
    const auto states = read_states(argv[2], model.nv);
    if (states.empty()) throw std::runtime_error(std::string(argv[2]) + ": no states");
    const int rounds = std::stoi(argv[3]);
    if (rounds < 1) throw std::runtime_error("ROUNDS must be >= 1");
    pin::Data data(model);
    std::ofstream out(argv[5]);
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[5]);
    out.precision(17);
    double diff = 0;
    for (const auto& s : states) {
      const Eigen::VectorXd a = pin::aba(model, data, s.q, s.qd, s.tau, pin::Convention::LOCAL);
      const Eigen::VectorXd b = pin::aba(model, data, s.q, s.qd, s.tau, pin::Convention::WORLD);
      diff = std::max(diff, (a - b).cwiseAbs().maxCoeff());
      for (Eigen::Index i = 0; i < a.size(); ++i) out << (i ? "," : "") << a[i];
      out << "\n";
    }
    out.close();
    double sink = 0;
    auto sweep = [&](pin::Convention c) {
      for (const auto& s : states) sink += pin::aba(model, data, s.q, s.qd, s.tau, c)[0];
    };
    const size_t per_round = states.size();
    const double local = median_ns(rounds, per_round, [&] { sweep(pin::Convention::LOCAL); });
    const double world = median_ns(rounds, per_round, [&] { sweep(pin::Convention::WORLD); });
    std::cout << local << " " << world << " " << diff << (sink == 12345.678 ? " " : "") << "\n";
  } catch (const std::exception& e) {
    std::cerr << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
