#include "ipopt_peer.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpTNLP.hpp>

#include "group_problem.hpp"

namespace coop::bench {

namespace {

using Ipopt::Index;
using Ipopt::Number;
constexpr Index kN = PandaModel::kDof;
constexpr Index kM = 6;

// One object for every solve: ReOptimizeTNLP needs the same TNLP.
class GroupNlp final : public Ipopt::TNLP {
 public:
  void set(const PotentialProblem& problem, const JointVector<double>& q_now,
           PeerTracker& tracker) {
    problem_ = &problem;
    q_now_ = q_now;
    tracker_ = &tracker;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = kN;
    m = kM;
    nnz_jac_g = kN * kM;
    nnz_h_lag = 0;  // limited-memory Hessian
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < kN; ++i) {
      x_l[i] = PandaModel::kQMin[static_cast<std::size_t>(i)];
      x_u[i] = PandaModel::kQMax[static_cast<std::size_t>(i)];
    }
    for (Index k = 0; k < kM; ++k) g_l[k] = g_u[k] = 0.0;
    return true;
  }
  bool get_starting_point(Index, bool, Number* x, bool, Number*, Number*, Index, bool,
                          Number*) override {
    Eigen::Map<JointVector<double>>{x} = q_now_;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& value) override {
    const JointVector<double> q = Eigen::Map<const JointVector<double>>(x);
    tracker_->see(q);
    value = potential(*problem_, q, nullptr);
    return true;
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad) override {
    JointVector<double> g;
    (void)potential(*problem_, Eigen::Map<const JointVector<double>>(x), &g);
    Eigen::Map<JointVector<double>>{grad} = g;
    return true;
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    Eigen::Map<Vec6<double>>{g} =
        poseConstraint(*problem_, Eigen::Map<const JointVector<double>>(x), nullptr);
    return true;
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {  // the structure: dense, row-major
      for (Index k = 0; k < kM * kN; ++k) {
        i_row[k] = k / kN;
        j_col[k] = k % kN;
      }
      return true;
    }
    Jacobian<double> J;
    (void)poseConstraint(*problem_, Eigen::Map<const JointVector<double>>(x), &J);
    Eigen::Map<Eigen::Matrix<double, kM, kN, Eigen::RowMajor>>{values} = J;
    return true;
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index, Number, Number, Number, Number, Number,
                             Number, Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    return !tracker_->shouldStop();  // false: Ipopt stops (User_Requested_Stop)
  }
  void finalize_solution(Ipopt::SolverReturn status, Index, const Number* x, const Number*,
                         const Number*, Index, const Number*, const Number*, Number,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_ = Eigen::Map<const JointVector<double>>(x);
    status_ = static_cast<int>(status);
  }

  JointVector<double> x_ = JointVector<double>::Zero();
  int status_ = 0;

 private:
  const PotentialProblem* problem_ = nullptr;
  JointVector<double> q_now_ = JointVector<double>::Zero();
  PeerTracker* tracker_ = nullptr;
};

}  // namespace

struct IpoptGroupPeer::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  Ipopt::SmartPtr<GroupNlp> nlp = new GroupNlp();
};

IpoptGroupPeer::IpoptGroupPeer() : impl_(std::make_unique<Impl>()) {
  Ipopt::OptionsList& o = *impl_->app->Options();
  o.SetIntegerValue("print_level", 0);
  o.SetStringValue("sb", "yes");  // PITFALLS: otherwise a banner per solve
  o.SetStringValue("hessian_approximation", "limited-memory");
  o.SetNumericValue("tol", 1e-12);
  o.SetIntegerValue("max_iter", 3000);
  impl_->app->Initialize();
}

IpoptGroupPeer::~IpoptGroupPeer() = default;

PeerRun IpoptGroupPeer::solve(const PotentialProblem& problem, const JointVector<double>& q_now,
                              const PeerStop& stop) {
  PeerTracker tracker(stop);
  const JointVector<double> start =
      q_now.cwiseMax(Eigen::Map<const JointVector<double>>(PandaModel::kQMin.data()))
          .cwiseMin(Eigen::Map<const JointVector<double>>(PandaModel::kQMax.data()));
  GroupNlp& nlp = *impl_->nlp;
  nlp.set(problem, start, tracker);
  // ReOptimizeTNLP would keep MUMPS' instance (its init and terminate are a
  // good part of a solve: perf) but, tried, it started from the previous
  // solve's state and missed the optimum; a fresh OptimizeTNLP per solve.
  (void)impl_->app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(impl_->nlp)));
  return tracker.finish(nlp.x_, nlp.status_);
}

}  // namespace coop::bench
