// The models that dump_models.py and dump_contacts.py write, rebuilt through Pinocchio's C++
// API, and the timing loop: shared by bench.cpp and contacts.cpp.
#pragma once
#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "pinocchio/multibody.hpp"

using namespace pinocchio;

// A contact of contacts.cpp: a point (3) or a surface (6) at `placement` in joint `parent`.
struct Contact {
  int kind;
  JointIndex parent;
  SE3 placement;
};

struct Robot {
  std::string name;
  Model model;
  FrameIndex tip = 0;
  std::vector<Contact> contacts;
  std::vector<Eigen::VectorXd> q, v, a, tau;
};

static std::vector<Robot> read(const char * path) {
  std::ifstream in(path);
  std::vector<Robot> robots;
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string tag;
    s >> tag;
    if (tag == "robot") {
      robots.emplace_back();
      int n;
      s >> robots.back().name >> n;
    } else if (tag == "joint") {
      Model & m = robots.back().model;
      std::string kind;
      double ax, ay, az;
      int parent;
      s >> kind >> ax >> ay >> az >> parent;
      double v[22];
      for (double & x : v) s >> x;
      Eigen::Matrix3d R;
      R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      SE3 placement(R, Eigen::Vector3d(v[9], v[10], v[11]));
      Eigen::Matrix3d I;
      I << v[16], v[17], v[19], v[17], v[18], v[20], v[19], v[20], v[21];
      Inertia inertia(v[12], Eigen::Vector3d(v[13], v[14], v[15]), I);
      std::string name = "j" + std::to_string(m.njoints);
      JointIndex id;
      if (kind == "RX") id = m.addJoint(parent, JointModelRX(), placement, name);
      else if (kind == "RY") id = m.addJoint(parent, JointModelRY(), placement, name);
      else if (kind == "RZ") id = m.addJoint(parent, JointModelRZ(), placement, name);
      else if (kind == "PX") id = m.addJoint(parent, JointModelPX(), placement, name);
      else if (kind == "PY") id = m.addJoint(parent, JointModelPY(), placement, name);
      else if (kind == "PZ") id = m.addJoint(parent, JointModelPZ(), placement, name);
      else if (kind == "FF") id = m.addJoint(parent, JointModelFreeFlyer(), placement, name);
      else id = m.addJoint(parent, JointModelRevoluteUnaligned(ax, ay, az), placement, name);
      m.appendBodyToJoint(id, inertia, SE3::Identity());
    } else if (tag == "tip") {
      Robot & r = robots.back();
      JointIndex parent;
      s >> parent;
      double v[12];
      for (double & x : v) s >> x;
      Eigen::Matrix3d R;
      R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      r.tip = r.model.addFrame(Frame("tip", parent, SE3(R, Eigen::Vector3d(v[9], v[10], v[11])), OP_FRAME));
    } else if (tag == "contact") {
      Contact c;
      s >> c.kind >> c.parent;
      double v[12];
      for (double & x : v) s >> x;
      Eigen::Matrix3d R;
      R << v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7], v[8];
      c.placement = SE3(R, Eigen::Vector3d(v[9], v[10], v[11]));
      robots.back().contacts.push_back(c);
    } else if (tag == "state") {
      Robot & r = robots.back();
      // q is NQ long (a free flyer's quaternion makes it one longer than v), then v, a, tau.
      const int n = r.model.nv, nq = r.model.nq;
      std::vector<double> x(nq + 3 * n);
      for (double & y : x) s >> y;
      auto seg = [&](int k) { return Eigen::Map<Eigen::VectorXd>(x.data() + nq + k * n, n); };
      r.q.push_back(Eigen::Map<Eigen::VectorXd>(x.data(), nq));
      r.v.push_back(seg(0));
      r.a.push_back(seg(1));
      r.tau.push_back(seg(2));
    }
  }
  return robots;
}

// Median over 15 rounds of the mean time per call, in ns.
template <class F> static double time_ns(size_t states, F f) {
  std::vector<double> rounds;
  const int reps = 2000;
  for (int round = 0; round < 15; ++round) {
    auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < reps; ++k) f(k % states);
    auto t1 = std::chrono::steady_clock::now();
    rounds.push_back(std::chrono::duration<double, std::nano>(t1 - t0).count() / reps);
  }
  std::sort(rounds.begin(), rounds.end());
  return rounds[rounds.size() / 2];
}
