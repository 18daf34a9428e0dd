# The Python client runs from the source tree; the build generates its
# protobuf modules (messages/) and places the smps-ctl launcher beside
# smps-service in ${CMAKE_BINARY_DIR}/bin.
set(SMPS_CLIENT_DIR ${CMAKE_CURRENT_SOURCE_DIR})
configure_file(smps-ctl.in ${CMAKE_BINARY_DIR}/bin/smps-ctl @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
