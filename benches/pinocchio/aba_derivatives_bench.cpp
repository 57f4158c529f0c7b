// Pinocchio's analytical ABA derivatives (pinocchio::computeABADerivatives: ∂q̈/∂q, ∂q̈/∂v,
// ∂q̈/∂τ = M⁻¹; Carpentier & Mansard, "Analytical derivatives of rigid body dynamics
// algorithms", RSS 2018) on a robot read from a URDF by Pinocchio's own parser or from the
// ZORO-1 model file, timed with the scheme of `packaging tree-probe --jacobian --time-rounds`:
// median over rounds of the mean time per call, one sweep over the states per round.
//
// aba_derivatives_bench (urdf URDF GRAVITY | dh MODEL) STATES ROUNDS JACOBIANS_OUT
//   STATES: CSV rows q[nv], v[nv], tau[nv], a[nv] (a header line allowed);
//   JACOBIANS_OUT: per state one CSV row ∂q̈/∂q, ∂q̈/∂v, ∂q̈/∂τ, each row-major, written
//           before the timing so that the caller checks the code it times.
// Prints `ns_per_call` on one line.
#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>

#include "bench_common.hpp"
#include "dh_model.hpp"

#include <iostream>

namespace pin = pinocchio;

int main(int argc, char** argv) {
  const std::string kind = argc > 1 ? argv[1] : "";
  const int extra = kind == "urdf" ? 1 : 0;
  if (!(kind == "urdf" || kind == "dh") || argc != 6 + extra) {
    std::cerr << "usage: aba_derivatives_bench (urdf URDF GRAVITY | dh MODEL) STATES ROUNDS "
                 "JACOBIANS_OUT\n";
    return 2;
  }
  try {
    pin::Model model;
    if (kind == "urdf") {
      pin::urdf::buildModel(argv[2], model);
      model.gravity.linear(Eigen::Vector3d(0, 0, -std::stod(argv[3])));
    } else {
      model = read_model(argv[2]);
    }
    if (model.nq != model.nv) throw std::runtime_error("nq != nv: the states would not mean the same");
    const auto states = read_states(argv[3 + extra], model.nv);
    if (states.empty()) throw std::runtime_error("no states");
    const int rounds = std::stoi(argv[4 + extra]);
    if (rounds < 1) throw std::runtime_error("ROUNDS must be >= 1");
    pin::Data data(model);
    std::ofstream out(argv[5 + extra]);
    if (!out) throw std::runtime_error(std::string("cannot write ") + argv[5 + extra]);
    out.precision(17);
    const int n = model.nv;
    for (const auto& s : states) {
      pin::computeABADerivatives(model, data, s.q, s.qd, s.tau);
      // Minv: only the upper triangle is filled.
      data.Minv.triangularView<Eigen::StrictlyLower>() =
          data.Minv.transpose().triangularView<Eigen::StrictlyLower>();
      bool first = true;
      auto write = [&](const auto& m) {
        for (int i = 0; i < n; ++i)
          for (int j = 0; j < n; ++j) {
            out << (first ? "" : ",") << m(i, j);
            first = false;
          }
      };
      write(data.ddq_dq);
      write(data.ddq_dv);
      write(data.Minv);
      out << "\n";
    }
    out.close();
    double sink = 0;
    const double ns = median_ns(rounds, states.size(), [&] {
      for (const auto& s : states) {
        pin::computeABADerivatives(model, data, s.q, s.qd, s.tau);
        sink += data.ddq_dq(0, 0);
      }
    });
    std::cout << ns << (sink == 12345.678 ? " " : "") << "\n";
  } catch (const std::exception& e) {
    std::cerr << argv[2] << ": " << e.what() << "\n";
    return 1;
  }
  return 0;
}
