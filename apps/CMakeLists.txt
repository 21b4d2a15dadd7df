add_subdirectory(facet)
add_subdirectory(facet_bench)
add_subdirectory(facet_view)
add_subdirectory(facet_batch)
