// The ZORO-1 chain of `packaging dynamics-probe Zoro1 --write-model` as a pinocchio::Model (both
// Pinocchio benchmarks of packaging/bench-vs-pinocchio.sh read it).
//   N rows `alpha a d theta_offset mass cx cy cz Ixx Iyy Izz Ixy Ixz Iyz`, then `gx gy gz`.
#pragma once

#include <pinocchio/multibody/model.hpp>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

inline pinocchio::Model read_model(const std::string& path) {
  namespace pin = pinocchio;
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

