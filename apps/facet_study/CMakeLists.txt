add_executable(facet_study main.cpp)
target_link_libraries(facet_study PRIVATE facet::engine facet_engine_internal facet_oracle facet_cli
                                          facet_warnings)
