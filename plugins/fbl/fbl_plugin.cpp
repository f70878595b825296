// SPDX-License-Identifier: BSD-3-Clause
// fbl_plugin.cpp — exports FblController as the `fbl` controller plugin. The blimp is the only
// vehicle advertised; FblController itself accepts any vehicle with the same structure
// (vehicle_structure.hpp) and refuses others with a message saying why.
#include "fbl_controller.hpp"
#include "fbl_schema.hpp"

#include <nrtrack/sdk/controller.hpp>

NRTRACK_CONTROLLER_PLUGIN(nrtrack::fbl::FblController, "fbl", "1.0.0",
                          "feedback linearisation of [x y z psi] with roll/pitch high-order CBFs, "
                          "exact QP every tick (the paper's blimp baseline, bugs fixed)",
                          "blimp", nrtrack::fbl::kFblParams)
