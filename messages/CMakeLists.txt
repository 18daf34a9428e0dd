# The protobuf schemas, compiled for C++ (library smps_messages) and for
# Python (into the build tree's python/ folder, used by the client).
set(SMPS_PROTOS
  ${CMAKE_CURRENT_SOURCE_DIR}/smps/v1/scene.proto)
file(GLOB SMPS_SERVICE_PROTOS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/smps/v1/service.proto)
list(APPEND SMPS_PROTOS ${SMPS_SERVICE_PROTOS})

add_library(smps_messages STATIC)
set_target_properties(smps_messages PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(smps_messages PUBLIC protobuf::libprotobuf)
target_include_directories(smps_messages PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/cpp>)
set(_gen ${CMAKE_CURRENT_BINARY_DIR}/cpp)
file(MAKE_DIRECTORY ${_gen})
protobuf_generate(TARGET smps_messages LANGUAGE cpp PROTOS ${SMPS_PROTOS}
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR} PROTOC_OUT_DIR ${_gen})

# Python modules: <build>/python/smps/v1/*_pb2.py
set(SMPS_PYTHON_OUT ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "")
file(MAKE_DIRECTORY ${SMPS_PYTHON_OUT})
set(_py_outputs)
foreach(proto ${SMPS_PROTOS})
  get_filename_component(_name ${proto} NAME_WE)
  list(APPEND _py_outputs ${SMPS_PYTHON_OUT}/smps/v1/${_name}_pb2.py)
endforeach()
add_custom_command(OUTPUT ${_py_outputs}
  COMMAND protobuf::protoc --python_out=${SMPS_PYTHON_OUT} -I ${CMAKE_CURRENT_SOURCE_DIR} ${SMPS_PROTOS}
  DEPENDS ${SMPS_PROTOS}
  COMMENT "Generating Python protobuf modules")
add_custom_target(smps_messages_python ALL DEPENDS ${_py_outputs})
