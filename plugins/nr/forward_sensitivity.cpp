// forward_sensitivity.cpp — see forward_sensitivity.hpp.
#include "forward_sensitivity.hpp"

#include <array>
#include <stdexcept>
#include <string>

namespace nrtrack::nr {
namespace {

// NX states and NT tangent directions, either a compile-time size or Eigen::Dynamic.
//
// The state and its tangents live side by side in one nx x (1 + nt) column-major block: column 0
// is x, columns 1..nt the tangents. The jvp contract (xdot, then the nx x k tangent block) maps
// onto such a block with two pointers, and every RK4 combination is a single loop over it.
template <int NX, int NT>
class ForwardSensitivity final : public Predictor {
  static constexpr int kCols = NT == Eigen::Dynamic ? Eigen::Dynamic : NT + 1;
  static constexpr int kMaxRows = NX == Eigen::Dynamic ? kMaxStates : NX;
  static constexpr int kMaxCols = NT == Eigen::Dynamic ? NRTRACK_MAX_TANGENTS + 1 : NT + 1;
  using Block = Eigen::Matrix<double, NX, kCols, Eigen::ColMajor, kMaxRows, kMaxCols>;
  // du seeds: nu x nt, the identity on the input directions and zero for the rate direction.
  using InputSeed = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                  kMaxChannels, NRTRACK_MAX_TANGENTS>;

 public:
  ForwardSensitivity(const sdk::Vehicle& vehicle, const Horizon& horizon, RateTerm rate)
      : vehicle_(vehicle),
        horizon_(horizon),
        nx_(vehicle.nx()),
        nu_(vehicle.nu()),
        ny_(vehicle.ny()),
        nt_(vehicle.nu() + (rate == RateTerm::kSensitivity ? 1 : 0)),
        rate_(rate) {
    for (int i = 0; i < ny_; ++i) outputs_[i] = vehicle.output_state(i);
    seed_.setZero(nu_, nt_);
    seed_.leftCols(nu_).setIdentity();
    for (Block* b : {&z_, &stage_, &k_, &sum_}) b->setZero(nx_, 1 + nt_);
    end_rate_.setZero(nx_);
  }

  void predict(const double* x, const double* u, Prediction& out) override {
    z_.col(0) = Eigen::Map<const Eigen::VectorXd>(x, nx_);
    z_.rightCols(nt_).setZero();
    // The rate direction starts as the state's motion now, f(x0, u); the input directions start
    // at zero because x0 does not depend on u.
    if (rate_ == RateTerm::kSensitivity) vehicle_.f(x, u, z_.col(nt_).data());

    if (horizon_.integrator == Integrator::kRk4) {
      for (int n = 0; n < horizon_.steps; ++n) rk4_step(u);
    } else {
      for (int n = 0; n < horizon_.steps; ++n) euler_step(u);
    }

    if (rate_ == RateTerm::kEndState) vehicle_.f(z_.col(0).data(), u, end_rate_.data());
    for (int i = 0; i < ny_; ++i) {
      const int s = outputs_[i];
      out.y(i) = z_(s, 0);
      for (int j = 0; j < nu_; ++j) out.J(i, j) = z_(s, 1 + j);
      out.rate(i) = rate_ == RateTerm::kSensitivity ? z_(s, nt_)
                    : rate_ == RateTerm::kEndState  ? end_rate_(s)
                                                    : 0.0;
    }
  }

 private:
  // dz = [f(z0, u) | A z_tangents + B seed]: one vehicle evaluation for all tangents.
  void derivative(const Block& z, const double* u, Block& dz) const {
    vehicle_.jvp(z.data(), u, nt_, z.data() + nx_, seed_.data(), dz.data(), dz.data() + nx_);
  }

  void euler_step(const double* u) {
    derivative(z_, u, k_);
    z_ += horizon_.step_s * k_;
  }

  // Classical RK4 applied to state and tangents alike (which is what differentiating the RK4
  // update gives, because the tangent equation is linear in the tangents). Each stage's
  // accumulation and next stage point are formed in one pass over the block.
  void rk4_step(const double* u) {
    const double h = horizon_.step_s, half = 0.5 * h;
    derivative(z_, u, k_);
    combine<true>(1.0, half);
    derivative(stage_, u, k_);
    combine<false>(2.0, half);
    derivative(stage_, u, k_);
    combine<false>(2.0, h);
    derivative(stage_, u, k_);
    const int n = static_cast<int>(z_.size());
    double* z = z_.data();
    const double *k = k_.data(), *sum = sum_.data();
    for (int i = 0; i < n; ++i) z[i] += (h / 6.0) * (sum[i] + k[i]);
  }

  // sum = (First ? 0 : sum) + weight * k and stage = z + step * k, elementwise.
  template <bool First>
  void combine(double weight, double step) {
    const int n = static_cast<int>(z_.size());
    const double *z = z_.data(), *k = k_.data();
    double *sum = sum_.data(), *stage = stage_.data();
    for (int i = 0; i < n; ++i) {
      sum[i] = (First ? 0.0 : sum[i]) + weight * k[i];
      stage[i] = z[i] + step * k[i];
    }
  }

  sdk::Vehicle vehicle_;
  Horizon horizon_;
  int nx_, nu_, ny_, nt_;
  RateTerm rate_;
  std::array<int, kMaxChannels> outputs_{};
  InputSeed seed_;
  Block z_, stage_, k_, sum_;
  StateVector end_rate_;  // f at the predicted end state (RateTerm::kEndState)
};

template <int NX, int NT>
std::unique_ptr<Predictor> make(const sdk::Vehicle& v, const Horizon& h, RateTerm rate) {
  return std::make_unique<ForwardSensitivity<NX, NT>>(v, h, rate);
}

}  // namespace

std::unique_ptr<Predictor> make_forward_sensitivity(const sdk::Vehicle& vehicle,
                                                    const Horizon& horizon, RateTerm rate) {
  const int nx = vehicle.nx();
  const int nt = vehicle.nu() + (rate == RateTerm::kSensitivity ? 1 : 0);
  if (nx > kMaxStates || nt > NRTRACK_MAX_TANGENTS)
    throw std::invalid_argument("the nr predictor handles at most " + std::to_string(kMaxStates) +
                                " states and " + std::to_string(NRTRACK_MAX_TANGENTS) +
                                " tangent directions");
  // Compile-time sizes let Eigen unroll the stage combinations for the shipped vehicles.
  if (nx == 12 && nt == 5) return make<12, 5>(vehicle, horizon, rate);
  if (nx == 12 && nt == 4) return make<12, 4>(vehicle, horizon, rate);
  if (nx == 9 && nt == 4) return make<9, 4>(vehicle, horizon, rate);
  if (nx == 9 && nt == 5) return make<9, 5>(vehicle, horizon, rate);
  return make<Eigen::Dynamic, Eigen::Dynamic>(vehicle, horizon, rate);
}

}  // namespace nrtrack::nr
