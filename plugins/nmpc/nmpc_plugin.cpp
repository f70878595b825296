// SPDX-License-Identifier: BSD-3-Clause
// nmpc_plugin.cpp — exports NmpcController as the `nmpc` controller plugin (any vehicle).
#include "nmpc_controller.hpp"
#include "nmpc_schema.hpp"

#include <nrtrack/sdk/controller.hpp>

NRTRACK_CONTROLLER_PLUGIN(nrtrack::nmpc::NmpcController, "nmpc", "1.0.0",
                          "nonlinear MPC: single shooting over the inputs, exact adjoint "
                          "gradient, NLopt (SLSQP/LBFGS/MMA/CCSAQ) with the input box",
                          "*", nrtrack::nmpc::kSchema)
