# SPDX-License-Identifier: MIT
# The study tool, one file per phase (docs/STUDY.md): scenes, measure (render, time, the oracle's
# ray cast), sweeps, model_fit (the fit and its calibration), heldout (the proof), peer,
# meshes, outline_cases and outputs; main.cpp reads the flags and runs them in order.
add_executable(facet_study main.cpp scenes.cpp measure.cpp sweeps.cpp model_fit.cpp heldout.cpp
                           peer.cpp outline_cases.cpp outputs.cpp meshes.cpp)
target_link_libraries(facet_study PRIVATE facet::engine facet_engine_internal facet_oracle facet_cli
                                          facet_warnings)
