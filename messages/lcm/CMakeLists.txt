# The lcm-gen types of smps-service's status, diagnostics and log channels
# (P_STATUS_LCM, P_DIAG_LCM, P_LOG_LCM beside the protobuf ones), so that
# lcm-spy and LCM tools without protobuf decode them:
#   C++ headers  <build>/messages/lcm/cpp/smpslcm/*.hpp  (smps_lcm_types; the service encodes with them)
#   Python       <build>/python/smpslcm/*.py             (standard library only; the tests decode recordings)
#   Java         <build>/share/java/smps-lcm-types.jar   (scripts/smps-spy puts it on lcm-spy's classpath)
find_program(SMPS_LCM_GEN lcm-gen REQUIRED)
set(SMPS_LCM_TYPES
  ${CMAKE_CURRENT_SOURCE_DIR}/status_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/diagnostics_t.lcm
  ${CMAKE_CURRENT_SOURCE_DIR}/log_t.lcm)
set(_cpp ${CMAKE_CURRENT_BINARY_DIR}/cpp)
set(_cpp_out)
set(_py_out ${SMPS_PYTHON_OUT}/smpslcm/__init__.py)
set(_java_src)
foreach(type ${SMPS_LCM_TYPES})
  get_filename_component(_name ${type} NAME_WE)
  list(APPEND _cpp_out ${_cpp}/smpslcm/${_name}.hpp)
  list(APPEND _py_out ${SMPS_PYTHON_OUT}/smpslcm/${_name}.py)
  list(APPEND _java_src ${CMAKE_CURRENT_BINARY_DIR}/java/smpslcm/${_name}.java)
endforeach()

add_custom_command(OUTPUT ${_cpp_out}
  COMMAND ${SMPS_LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${_cpp} ${SMPS_LCM_TYPES}
  DEPENDS ${SMPS_LCM_TYPES}
  COMMENT "Generating the lcm-gen C++ types")
add_custom_target(smps_lcm_cpp DEPENDS ${_cpp_out})
add_library(smps_lcm_types INTERFACE)
target_include_directories(smps_lcm_types INTERFACE ${_cpp})
add_dependencies(smps_lcm_types smps_lcm_cpp)

# lcm-gen writes the package's __init__.py afresh from the types it is given.
add_custom_command(OUTPUT ${_py_out}
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${SMPS_PYTHON_OUT}/smpslcm
  COMMAND ${SMPS_LCM_GEN} --python --ppath ${SMPS_PYTHON_OUT} ${SMPS_LCM_TYPES}
  DEPENDS ${SMPS_LCM_TYPES}
  COMMENT "Generating the lcm-gen Python types")
add_custom_target(smps_lcm_python ALL DEPENDS ${_py_out})

# The jar needs a JDK (javac, jar) and LCM's own jar; without them the build
# goes on and lcm-spy shows these channels undecoded.
find_package(Java COMPONENTS Development)
set(SMPS_LCM_JAR_DEPENDENCY /usr/share/java/lcm.jar CACHE FILEPATH "LCM's Java classes (liblcm-java)")
if(Java_FOUND AND EXISTS ${SMPS_LCM_JAR_DEPENDENCY})
  set(_jar ${CMAKE_BINARY_DIR}/share/java/smps-lcm-types.jar)
  set(_classes ${CMAKE_CURRENT_BINARY_DIR}/classes)
  add_custom_command(OUTPUT ${_jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${CMAKE_CURRENT_BINARY_DIR}/java ${_classes}
    COMMAND ${SMPS_LCM_GEN} --java --jpath ${CMAKE_CURRENT_BINARY_DIR}/java ${SMPS_LCM_TYPES}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${_classes} ${CMAKE_BINARY_DIR}/share/java
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${SMPS_LCM_JAR_DEPENDENCY} -d ${_classes} ${_java_src}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${_jar} -C ${_classes} .
    DEPENDS ${SMPS_LCM_TYPES}
    COMMENT "Building the lcm-gen Java types into smps-lcm-types.jar")
  add_custom_target(smps_lcm_jar ALL DEPENDS ${_jar})
  install(FILES ${_jar} DESTINATION ${CMAKE_INSTALL_DATADIR}/java)
else()
  message(STATUS "smps-lcm-types.jar not built: no JDK (javac, jar) or no ${SMPS_LCM_JAR_DEPENDENCY}")
endif()
