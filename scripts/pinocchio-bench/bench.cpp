// Times Pinocchio's algorithms on the reference URDFs, the same way benches/dynamics.rs
// times ours: the thread's CPU time per call in the fastest of 101 batches of 2000 calls,
// one state per arm.
// Built and run by scripts/pinocchio-bench/run.sh (Pinocchio from PyPI's `pin` wheel,
// its headers compiled here with -O3 -march=native, no explicit template instantiation).
// Arguments: pairs of arm name and a model file that run.sh wrote from the URDF with
// pinocchio's own parser (Model.saveToBinary).
#include <pinocchio/multibody.hpp>
#include <pinocchio/serialization.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

static double thread_ns() {
  timespec t;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e9 + t.tv_nsec;
}

template <typename F> static double fastest_ns(F &&f, int batch = 2000, int batches = 101) {
  for (int i = 0; i < batch * 10; ++i) f();  // warm-up
  std::vector<double> per_call;
  for (int b = 0; b < batches; ++b) {
    double t0 = thread_ns();
    for (int i = 0; i < batch; ++i) f();
    per_call.push_back((thread_ns() - t0) / batch);
  }
  // The fastest batch: the machine's noise (other tenants, interrupts) only adds time.
  return *std::min_element(per_call.begin(), per_call.end());
}

int main(int argc, char **argv) {
  using namespace pinocchio;
  for (int k = 1; k + 1 < argc; k += 2) {
    const std::string arm = argv[k];
    Model model;
    model.loadFromBinary(argv[k + 1]);
    Data data(model);
    Eigen::VectorXd q = Eigen::VectorXd::LinSpaced(model.nq, -2.0, 2.5);
    Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(model.nv, 0.7, -0.9);
    Eigen::VectorXd a = Eigen::VectorXd::LinSpaced(model.nv, -0.5, 0.8);
    Data::Matrix6x J = Data::Matrix6x::Zero(6, model.nv);
    const JointIndex last = model.njoints - 1;
    volatile double sink = 0;
    auto report = [&](const char *name, double ns) {
      std::printf("%s\t%s\t%.1f\n", arm.c_str(), name, ns);
    };
    report("rnea", fastest_ns([&] { sink = rnea(model, data, q, v, a)[0]; }));
    report("crba", fastest_ns([&] { sink = crba(model, data, q)(0, 0); }));
    report("aba", fastest_ns([&] { sink = aba(model, data, q, v, a)[0]; }));
    report("coriolis", fastest_ns([&] { sink = computeCoriolisMatrix(model, data, q, v)(0, 0); }));
    report("nle", fastest_ns([&] { sink = nonLinearEffects(model, data, q, v)[0]; }));
    report("gravity", fastest_ns([&] { sink = computeGeneralizedGravity(model, data, q)[0]; }));
    report("minv", fastest_ns([&] { sink = computeMinverse(model, data, q)(0, 0); }));
    report("fk", fastest_ns([&] { forwardKinematics(model, data, q); sink = data.oMi[last].translation()[0]; }));
    report("jacobian", fastest_ns([&] { computeJointJacobian(model, data, q, last, J); sink = J(0, 0); }));
    report("rnea_derivatives", fastest_ns([&] { computeRNEADerivatives(model, data, q, v, a); sink = data.dtau_dq(0, 0); }));
    report("aba_derivatives", fastest_ns([&] { computeABADerivatives(model, data, q, v, a); sink = data.ddq_dq(0, 0); }));
    (void)sink;
  }
}
