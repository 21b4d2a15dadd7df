add_executable(facet main.cpp)
target_link_libraries(facet PRIVATE facet::engine facet_cli facet_warnings)
