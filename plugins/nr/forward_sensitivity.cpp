// forward_sensitivity.cpp — see forward_sensitivity.hpp.
#include "forward_sensitivity.hpp"

#include <nrtrack/sdk/integrator.hpp>

#include <array>
#include <stdexcept>
#include <string>

namespace nrtrack::nr {
namespace {

// NX states and NT tangent directions, either a compile-time size or Eigen::Dynamic.
//
// The state and its tangents live side by side in one nx x (1 + nt) column-major block: column 0
// is x, columns 1..nt the tangents. The jvp contract (xdot, then the nx x k tangent block) maps
// onto such a block with two pointers, so the SDK's integrator steps the block as one.
template <int NX, int NT>
class ForwardSensitivity final : public Predictor {
  static constexpr int kCols = NT == Eigen::Dynamic ? Eigen::Dynamic : NT + 1;
  static constexpr int kMaxRows = NX == Eigen::Dynamic ? kMaxStates : NX;
  static constexpr int kMaxCols = NT == Eigen::Dynamic ? NRTRACK_MAX_TANGENTS + 1 : NT + 1;
  using Block = Eigen::Matrix<double, NX, kCols, Eigen::ColMajor, kMaxRows, kMaxCols>;
  using Stepper = sdk::ExplicitIntegrator<NX == Eigen::Dynamic ? sdk::kDynamicSize : NX,
                                          NT == Eigen::Dynamic ? sdk::kDynamicSize : NT>;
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
        rate_(rate),
        stepper_(nx_, nt_) {
    for (int i = 0; i < ny_; ++i) outputs_[i] = vehicle.output_state(i);
    seed_.setZero(nu_, nt_);
    seed_.leftCols(nu_).setIdentity();
    z_.setZero(nx_, 1 + nt_);
    end_rate_.setZero(nx_);
  }

  void predict(const double* x, const double* u, Prediction& out) override {
    z_.col(0) = Eigen::Map<const Eigen::VectorXd>(x, nx_);
    z_.rightCols(nt_).setZero();
    // The rate direction starts as the state's motion now, f(x0, u); the input directions start
    // at zero because x0 does not depend on u.
    if (rate_ == RateTerm::kSensitivity) vehicle_.f(x, u, z_.col(nt_).data());

    // dz = [f(z0, u) | A z_tangents + B seed]: one vehicle evaluation for all tangents.
    auto derivative = [&](int, const double* z, double* dz) {
      vehicle_.jvp(z, u, nt_, z + nx_, seed_.data(), dz, dz + nx_);
    };
    if (horizon_.integrator == sdk::Integrator::kRk4) {
      for (int n = 0; n < horizon_.steps; ++n)
        stepper_.template step<sdk::Integrator::kRk4>(horizon_.step_s, z_.data(), derivative);
    } else {
      for (int n = 0; n < horizon_.steps; ++n)
        stepper_.template step<sdk::Integrator::kEuler>(horizon_.step_s, z_.data(), derivative);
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
  sdk::Vehicle vehicle_;
  Horizon horizon_;
  int nx_, nu_, ny_, nt_;
  RateTerm rate_;
  std::array<int, kMaxChannels> outputs_{};
  InputSeed seed_;
  Block z_;
  Stepper stepper_;       // the stage workspace for the whole block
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
