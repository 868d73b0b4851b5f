# The negotiation hub (Linux, Pi-class boards).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/laser/CMakeLists.txt)
  add_subdirectory(laser)
endif()
