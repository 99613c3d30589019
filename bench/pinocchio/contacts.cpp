// Pinocchio's native contact dynamics on the models dump_contacts.py writes, every contact
// active: constraintDynamics, impulseDynamics (restitution 0.5), and each followed by its
// derivatives (computeConstraintDynamicsDerivatives, computeImpulseDynamicsDerivatives), as
// dyngen's derivative functions solve the contacts too. Median ns per call over the states.
// Pinocchio's code generation cannot produce these (pinocchio#2121). Beside them, the
// unconstrained derivatives they are built on (computeRNEADerivatives, computeABADerivatives),
// the forward dynamics and M^-1, native. Built by contacts.sh.
#include <iostream>

#include "pinocchio/algorithm/aba-derivatives.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/constrained-dynamics.hpp"
#include "pinocchio/algorithm/rnea-derivatives.hpp"
#include "pinocchio/algorithm/constrained-dynamics-derivatives.hpp"
#include "pinocchio/algorithm/impulse-dynamics.hpp"
#include "pinocchio/algorithm/impulse-dynamics-derivatives.hpp"

#include "models.hpp"

int main(int argc, char ** argv) {
  if (argc < 2) {
    std::cerr << "usage: contacts MODELS.txt\n";
    return 2;
  }
  for (Robot & r : read(argv[1])) {
    Data data(r.model);
    const size_t n = r.q.size();
    PINOCCHIO_STD_VECTOR_WITH_EIGEN_ALLOCATOR(RigidConstraintModel) models;
    PINOCCHIO_STD_VECTOR_WITH_EIGEN_ALLOCATOR(RigidConstraintData) datas;
    for (const Contact & c : r.contacts) {
      const ContactType kind = c.kind == 6 ? CONTACT_6D : CONTACT_3D;
      models.emplace_back(kind, r.model, c.parent, c.placement, LOCAL_WORLD_ALIGNED);
    }
    for (const auto & m : models) datas.emplace_back(m);
    initConstraintDynamics(r.model, data, models, datas);
    int nc = 0;
    for (const Contact & c : r.contacts) nc += c.kind;
    const int nv = r.model.nv;
    Eigen::MatrixXd ddq_dq(nv, nv), ddq_dv(nv, nv), ddq_dtau(nv, nv), dl_dq(nc, nv), dl_dv(nc, nv), dl_dtau(nc, nv);
    ProximalSettings settings(1e-12, 0.0, 1);
    auto out = [&](const char * what, double ns) { std::cout << r.name << " " << what << " " << ns << "\n"; };
    out("contact_dynamics_native", time_ns(n, [&](size_t k) {
      constraintDynamics(r.model, data, r.q[k], r.v[k], r.tau[k], models, datas, settings);
    }));
    out("impulse_dynamics_native", time_ns(n, [&](size_t k) {
      impulseDynamics(r.model, data, r.q[k], r.v[k], models, datas, 0.5, settings);
    }));
    out("contact_dynamics_derivatives_native", time_ns(n, [&](size_t k) {
      constraintDynamics(r.model, data, r.q[k], r.v[k], r.tau[k], models, datas, settings);
      computeConstraintDynamicsDerivatives(r.model, data, models, datas, settings, ddq_dq, ddq_dv, ddq_dtau, dl_dq, dl_dv, dl_dtau);
    }));
    out("impulse_dynamics_derivatives_native", time_ns(n, [&](size_t k) {
      impulseDynamics(r.model, data, r.q[k], r.v[k], models, datas, 0.5, settings);
      computeImpulseDynamicsDerivatives(r.model, data, models, datas, 0.5, settings, ddq_dq, ddq_dv, dl_dq, dl_dv);
    }));
    Eigen::MatrixXd dq(nv, nv), dv(nv, nv), da(nv, nv);
    Eigen::VectorXd a = Eigen::VectorXd::Zero(nv);
    out("rnea_derivatives_native", time_ns(n, [&](size_t k) {
      computeRNEADerivatives(r.model, data, r.q[k], r.v[k], a, dq, dv, da);
    }));
    out("aba_derivatives_native", time_ns(n, [&](size_t k) {
      computeABADerivatives(r.model, data, r.q[k], r.v[k], r.tau[k], dq, dv, da);
    }));
    out("aba_native", time_ns(n, [&](size_t k) { aba(r.model, data, r.q[k], r.v[k], r.tau[k]); }));
    out("minv_native", time_ns(n, [&](size_t k) { computeMinverse(r.model, data, r.q[k]); }));
  }
  return 0;
}
