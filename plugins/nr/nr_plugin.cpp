// SPDX-License-Identifier: BSD-3-Clause
// nr_plugin.cpp — exports NrController as the `nr` controller plugin.
#include "nr_controller.hpp"
#include "nr_schema.hpp"

#include <nrtrack/sdk/controller.hpp>

NRTRACK_CONTROLLER_PLUGIN(nrtrack::nr::NrController, "nr", "1.0.0",
                          "Newton-Raphson flow tracking with a lookahead prediction, exact "
                          "forward-mode sensitivities and an integral CBF on the inputs "
                          "(Morales-Cuadrado, Wardi et al.)",
                          "*", nrtrack::nr::schema::kParams)
