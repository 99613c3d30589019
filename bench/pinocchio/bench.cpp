// Pinocchio native and Pinocchio + CppADCodeGen timings on the models that dump_models.py
// writes: median ns per call over the dumped random states. Built by run.sh.
#include <cstdlib>
#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "pinocchio/codegen/cppadcg.hpp"
#include "pinocchio/multibody.hpp"
#include "pinocchio/algorithm/aba.hpp"
#include "pinocchio/algorithm/crba.hpp"
#include "pinocchio/algorithm/rnea.hpp"
#include "pinocchio/algorithm/frames.hpp"
#include "pinocchio/algorithm/jacobian.hpp"
#include "pinocchio/algorithm/regressor.hpp"
#include "pinocchio/algorithm/centroidal.hpp"
#include "pinocchio/algorithm/rnea-derivatives.hpp"
#include "pinocchio/algorithm/aba-derivatives.hpp"
#include "pinocchio/algorithm/joint-configuration.hpp"
#include "pinocchio/codegen/cppadcg-algo.hpp"

#include "models.hpp"


using namespace pinocchio;

// Compiles the generated code with -O3 and -march=$MARCH (native by default, as run.sh sets it)
// as separate flags.
template <class Base> struct Native : Base {
  using Base::Base;
  // With REUSE set, a library this directory already holds is loaded as it is (the same models
  // and target: a quiet re-timing without the minutes of generation and gcc).
  void build() {
    this->initLib();
    const char * reuse = std::getenv("REUSE");
    if (reuse && *reuse && this->existLib()) {
      this->loadLib(false);
      return;
    }
    CppAD::cg::GccCompiler<double> compiler("/usr/bin/gcc");
    std::vector<std::string> flags = compiler.getCompileFlags();
    flags[0] = "-O3";
    const char * march = std::getenv("MARCH");
    flags.push_back(std::string("-march=") + (march && *march ? march : "native"));
    compiler.setCompileFlags(flags);
    this->dynamicLibManager_ptr->createDynamicLibrary(compiler, false);
    this->loadLib(false);
  }
};

int main(int argc, char ** argv) {
  if (argc < 2) {
    std::cerr << "usage: bench MODELS.txt\n";
    return 2;
  }
  for (Robot & r : read(argv[1])) {
    Data data(r.model);
    const size_t n = r.q.size();
    auto out = [&](const char * what, double ns) { std::cout << r.name << " " << what << " " << ns << "\n"; };
    // How long Pinocchio's code generation takes (tracing, CppADCodeGen, gcc -O3), on stderr.
    auto built = [&](const char * what, auto build) {
      const auto t0 = std::chrono::steady_clock::now();
      build();
      const auto t1 = std::chrono::steady_clock::now();
      std::cerr << r.name << " " << what << " generated and compiled in "
                << std::chrono::duration<double>(t1 - t0).count() << " s" << std::endl;
    };
    out("rnea_native", time_ns(n, [&](size_t k) { rnea(r.model, data, r.q[k], r.v[k], r.a[k]); }));
    out("crba_native", time_ns(n, [&](size_t k) { crba(r.model, data, r.q[k]); }));
    out("aba_native", time_ns(n, [&](size_t k) { aba(r.model, data, r.q[k], r.v[k], r.tau[k]); }));
    out("gravity_native", time_ns(n, [&](size_t k) { computeGeneralizedGravity(r.model, data, r.q[k]); }));
    out("coriolis_matrix_native", time_ns(n, [&](size_t k) { computeCoriolisMatrix(r.model, data, r.q[k], r.v[k]); }));
    if (r.tip != 0) {
      out("pose_native", time_ns(n, [&](size_t k) {
        forwardKinematics(r.model, data, r.q[k]);
        updateFramePlacements(r.model, data);
      }));
      Data::Matrix6x J(6, r.model.nv);
      out("jacobian_native", time_ns(n, [&](size_t k) {
        J.setZero();
        computeFrameJacobian(r.model, data, r.q[k], r.tip, LOCAL_WORLD_ALIGNED, J);
      }));
    }
    if (r.model.joints[1].shortname() == "JointModelFreeFlyer") {
      out("centroidal_map_native", time_ns(n, [&](size_t k) { computeCentroidalMap(r.model, data, r.q[k]); }));
    }
    out("regressor_native", time_ns(n, [&](size_t k) { computeJointTorqueRegressor(r.model, data, r.q[k], r.v[k], r.a[k]); }));
    Data::MatrixXs dq(r.model.nv, r.model.nv), dv(r.model.nv, r.model.nv), da(r.model.nv, r.model.nv);
    out("rnea_derivatives_native", time_ns(n, [&](size_t k) {
      computeRNEADerivatives(r.model, data, r.q[k], r.v[k], r.a[k], dq, dv, da);
    }));
    out("aba_derivatives_native", time_ns(n, [&](size_t k) {
      computeABADerivatives(r.model, data, r.q[k], r.v[k], r.tau[k], dq, dv, da);
    }));
    out("minv_native", time_ns(n, [&](size_t k) { computeMinverse(r.model, data, r.q[k]); }));
    Native<CodeGenRNEA<double>> rnea_cg(r.model, "rnea", "cg_rnea_" + r.name);
    built("rnea_cg", [&] { rnea_cg.build(); });
    out("rnea_codegen", time_ns(n, [&](size_t k) { rnea_cg.evalFunction(r.q[k], r.v[k], r.a[k]); }));
    Native<CodeGenCRBA<double>> crba_cg(r.model, "crba", "cg_crba_" + r.name);
    built("crba_cg", [&] { crba_cg.build(); });
    out("crba_codegen", time_ns(n, [&](size_t k) { crba_cg.evalFunction(r.q[k]); }));
    Native<CodeGenABA<double>> aba_cg(r.model, "aba", "cg_aba_" + r.name);
    built("aba_cg", [&] { aba_cg.build(); });
    out("aba_codegen", time_ns(n, [&](size_t k) { aba_cg.evalFunction(r.q[k], r.v[k], r.tau[k]); }));
    Native<CodeGenRNEADerivatives<double>> rnea_d_cg(r.model, "partial_rnea", "cg_partial_rnea_" + r.name);
    built("rnea_d_cg", [&] { rnea_d_cg.build(); });
    out("rnea_derivatives_codegen", time_ns(n, [&](size_t k) { rnea_d_cg.evalFunction(r.q[k], r.v[k], r.a[k]); }));
    Native<CodeGenABADerivatives<double>> aba_d_cg(r.model, "partial_aba", "cg_partial_aba_" + r.name);
    built("aba_d_cg", [&] { aba_d_cg.build(); });
    out("aba_derivatives_codegen", time_ns(n, [&](size_t k) { aba_d_cg.evalFunction(r.q[k], r.v[k], r.tau[k]); }));
    Native<CodeGenMinv<double>> minv_cg(r.model, "minv", "cg_minv_" + r.name);
    built("minv_cg", [&] { minv_cg.build(); });
    out("minv_codegen", time_ns(n, [&](size_t k) { minv_cg.evalFunction(r.q[k]); }));
  }
  return 0;
}
