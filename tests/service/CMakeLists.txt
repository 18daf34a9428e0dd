# smps-service tests (label "service"): the command handling and run thread
# in-process (a recording bus and LCM's memq://), and the daemon as a real
# process over udpm on loopback.
file(GLOB SMPS_SERVICE_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(t ${SMPS_SERVICE_TESTS})
  smps_add_test(${t} smps_service_lib)
  get_filename_component(name ${t} NAME_WE)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_dependencies(${name} smps-service)
endforeach()
