// What both Pinocchio benchmarks share: the state file and the timing scheme of
// `packaging dynamics-probe --time-rounds` / `packaging tree-probe --time-rounds` (median over
// rounds of the mean time per call).
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

struct State {
  Eigen::VectorXd q, qd, tau;
};

static std::vector<State> read_states(const std::string& path, int n) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<State> out;
  std::string line;
  while (std::getline(in, line)) {
    std::vector<double> v;
    std::istringstream s(line);
    std::string tok;
    bool ok = true;
    while (std::getline(s, tok, ',')) {
      try {
        v.push_back(std::stod(tok));
      } catch (...) {
        ok = false;
        break;
      }
    }
    if (!ok || v.empty()) continue;  // header
    if ((int)v.size() != 4 * n) throw std::runtime_error("state row needs 4N numbers");
    State st{Eigen::Map<Eigen::VectorXd>(v.data(), n), Eigen::Map<Eigen::VectorXd>(v.data() + n, n),
             Eigen::Map<Eigen::VectorXd>(v.data() + 2 * n, n)};
    out.push_back(st);
  }
  return out;
}

template <class F>
static double median_ns(int rounds, size_t per_round, F f) {
  std::vector<double> v;
  for (int r = 0; r < rounds; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    auto t1 = std::chrono::steady_clock::now();
    v.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / per_round);
  }
  std::sort(v.begin(), v.end());
  return v[rounds / 2];
}
