# The fault layer: a preloadable library that makes one folder a full disk (full_disk.cc).
add_library(acrl_full_disk MODULE full_disk.cc)
target_link_libraries(acrl_full_disk PRIVATE ${CMAKE_DL_LIBS})
set_target_properties(acrl_full_disk PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

acrl_add_test(test_full_disk_layer SOURCES test_full_disk_layer.cc LIBS Qt6::Core)
if(TARGET test_full_disk_layer)
  add_dependencies(test_full_disk_layer acrl_full_disk)
endif()
