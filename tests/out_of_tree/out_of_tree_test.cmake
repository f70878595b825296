# SPDX-License-Identifier: BSD-3-Clause
# Installs nrtrack into a scratch prefix, builds the point_mass plugin against the installed
# package only, and checks that the installed binary loads and evaluates it.
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK}/prefix
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "install failed: ${rc}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G ${GENERATOR}
                        -DCMAKE_PREFIX_PATH=${WORK}/prefix -DCMAKE_BUILD_TYPE=Release
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "configure failed: ${out}${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "build failed: ${out}${err}")
endif()
execute_process(COMMAND ${WORK}/prefix/bin/nrtrack plugins --json --plugin-dir ${WORK}/build
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out MATCHES "\"name\":\"point_mass\",\"kind\":\"vehicle\",\"version\":\"0.1.0\"")
  message(FATAL_ERROR "installed nrtrack did not list the plugin (${rc}): ${out}${err}")
endif()
if(NOT out MATCHES "\"name\":\"blimp\"")
  message(FATAL_ERROR "installed nrtrack lost its own plugins: ${out}")
endif()
# The out-of-tree build names no levels: its one file is the baseline. The installed plugins keep
# their level folders (lib/nrtrack/plugins/<level>/), so NRTRACK_ISA=baseline still finds all.
if(NOT out MATCHES "\"name\":\"point_mass\",[^}]*\"isa\":\"baseline\"")
  message(FATAL_ERROR "the out-of-tree plugin did not load as its baseline file: ${out}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E env NRTRACK_ISA=baseline
                        ${WORK}/prefix/bin/nrtrack plugins --json --plugin-dir ${WORK}/build
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# (A native build has no levels: its files say "native".)
string(REGEX REPLACE "\"isa\":\"(baseline|native)\"" "" other_levels "${out}")
if(rc OR NOT out MATCHES "\"name\":\"point_mass\"" OR other_levels MATCHES "\"isa\":")
  message(FATAL_ERROR "NRTRACK_ISA=baseline did not load every plugin's baseline file (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${WORK}/prefix/bin/nrtrack --plugin-dir ${WORK}/build model eval
                        --vehicle point_mass --x 0,0,0,0,1,2,3 --u 1,1,1,0.5 --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
# xdot = [v, yaw_rate, u - 0.5 v]
if(rc OR NOT out MATCHES "\"xdot\":\\[1,2,3,0.5,0.5,0,-0.5\\]")
  message(FATAL_ERROR "model eval through the out-of-tree plugin failed (${rc}): ${out}${err}")
endif()
# The folder alone makes it fly: nr's defaults and the trajectory ship inside the plugin.
execute_process(COMMAND ${WORK}/prefix/bin/nrtrack --plugin-dir ${WORK}/build simulate
                        --vehicle point_mass --controller nr --trajectory square --json
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc)
  message(FATAL_ERROR "nr did not fly the out-of-tree vehicle (${rc}): ${out}${err}")
endif()
if(err MATCHES "no config for controller")
  message(FATAL_ERROR "nr flew on its plugin defaults, not the vehicle's shipped config: ${err}")
endif()
string(JSON rmse GET "${out}" metrics rmse_position_m)
string(JSON trajectory GET "${out}" trajectory)
# The square's 2 m sides at 0.4 m/s with cubic corners: NR with a 1 s lookahead follows it to
# millimetres (measured 0.008 m); a broken config or trajectory gives metres or no flight.
if(NOT trajectory STREQUAL "square" OR rmse GREATER 0.1)
  message(FATAL_ERROR "point_mass on square: trajectory '${trajectory}', RMSE ${rmse} m (> 0.1): ${out}")
endif()
message(STATUS "out-of-tree plugin built against the installed package, loaded and flown "
               "(nr on its shipped square: RMSE ${rmse} m)")
