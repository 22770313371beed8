// A step allocates nothing: an evaluation's heap allocations do not grow with its step count.
// Counted are operator new (std containers and strings) and the library's own malloc calls
// (Eigen's), which this test binary links with -Wl,--wrap=malloc (tests/CMakeLists.txt).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "eval_fixture.h"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};  // both kinds
std::atomic<long> g_mallocs{0};      // malloc only

}  // namespace

extern "C" void* __real_malloc(std::size_t size);
extern "C" void* __wrap_malloc(std::size_t size) {
  if (g_counting) {
    ++g_allocations;
    ++g_mallocs;
  }
  return __real_malloc(size);
}

// every unaligned form, so that each new meets its own delete (the sanitizers check the pairs)
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (g_counting) ++g_allocations;
  return __real_malloc(size ? size : 1);
}
void* operator new(std::size_t size) {
  if (void* p = operator new(size, std::nothrow)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept { return operator new(size, std::nothrow); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace d2k {
namespace {

struct Counted {
  long allocations = 0;
  long steps = 0;
};

// the second evaluation in a workspace (the first makes its mjData)
Counted count_evaluation(const Design& d) {
  Workspace ws;
  evaluate(d, ws);
  g_allocations = 0;
  g_counting = true;
  const Evaluation e = evaluate(d, ws);
  g_counting = false;
  EXPECT_TRUE(e.ok()) << e.reason;
  EXPECT_TRUE(e.completed) << e.reason;
  return {g_allocations.load(), e.steps};
}

TEST(Allocation, AnEvaluationAllocatesTheSameForTwiceTheSteps) {
  for (const std::string name : {"arm_path", "payload_lift"}) {
    Task task = test::bundled_task(name);
    const Configuration robot = test::bundled_robot(name);
    const Counted normal = count_evaluation(test::prepare(task, robot));
    task.dt /= 2;
    const Counted fine = count_evaluation(test::prepare(task, robot));
    EXPECT_GT(fine.steps, normal.steps * 3 / 2) << name;
    EXPECT_GT(normal.allocations, 0) << name << ": the counting works";
    EXPECT_EQ(fine.allocations, normal.allocations)
        << name << ": " << normal.steps << " steps, " << fine.steps << " steps";
  }
}

TEST(Allocation, TheSriAllocatesOnlyWhenItsSizesChange) {
  // a 6 x 7 arm Jacobian; the first solve sizes the controller's scratch (Eigen's heap, inside
  // the library: the wrap sees it), later ones reuse it
  SriJoints joints;
  joints.lower = Eigen::VectorXd::Constant(7, -2);
  joints.upper = Eigen::VectorXd::Constant(7, 2);
  joints.qdot_max = Eigen::VectorXd::Constant(7, 3);
  joints.limited.assign(7, true);
  joints.is_base.assign(7, false);
  SriController sri(SriParams{}, joints);
  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, 7);
  for (int i = 0; i < 6; ++i) J(i, i) = 1.0 + 0.1 * i;
  J(0, 6) = 0.5;
  J(5, 6) = 0.3;
  Eigen::VectorXd xdot = Eigen::VectorXd::LinSpaced(6, 0.1, 0.6), q = Eigen::VectorXd::LinSpaced(7, -1.9, 1.9);
  auto count = [&](const Eigen::MatrixXd& jac) {
    g_allocations = 0;
    g_mallocs = 0;
    g_counting = true;
    const bool ok = sri.solve(jac, xdot, q).ok();
    g_counting = false;
    EXPECT_TRUE(ok);
  };
  count(J);
  EXPECT_GT(g_mallocs.load(), 0);
  count(J);
  EXPECT_EQ(g_allocations.load(), 0);
  // near a singularity the SVD decides: its scratch is sized on first use, then reused
  J(5, 5) = 1e-4;
  J(5, 6) = 0;
  count(J);
  count(J);
  EXPECT_EQ(g_allocations.load(), 0);
  EXPECT_GT(sri.solve(J, xdot, q).lambda, 0);
  // and back to the well-conditioned path
  J(5, 5) = 1.5;
  count(J);
  EXPECT_EQ(g_allocations.load(), 0);
}

}  // namespace
}  // namespace d2k
