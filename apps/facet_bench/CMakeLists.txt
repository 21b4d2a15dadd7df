add_executable(facet_bench main.cpp)
target_link_libraries(facet_bench PRIVATE facet::engine facet_cli facet_warnings)
