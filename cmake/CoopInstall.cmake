# cmake --install build/<preset> --prefix P: the headers of kinematics/ and the
# portable firmware core, coop::planner, the CMake package (find_package(coop):
# coop::kinematics, coop::firmware, coop::planner, Eigen3 as a dependency),
# the programs, the systemd units and example configurations, the READMEs.
# Components (one Debian package each, cmake/CoopPackaging.cmake):
#   dev    headers, library, CMake package          -> libcoop-dev
#   hub    coop-hub, coop-keygen, unit, hub.conf    -> coop-hub
#   robot  coop-robot, unit, robot.env              -> coop-robot
#   tools  coop-plan, coop-kin, the laser tools     (install only)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(COOP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/coop)

# The header-only targets point at the install tree once installed (set here
# so kinematics/ and firmware/ keep their one-line include directories).
set_target_properties(coop_kinematics PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/kinematics/include>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  EXPORT_NAME kinematics)
set_target_properties(coop_firmware PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES
    "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/firmware/include>;$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>"
  EXPORT_NAME firmware)
set(coop_exported coop_kinematics coop_firmware)
if(TARGET coop_planner)
  set_target_properties(coop_planner PROPERTIES EXPORT_NAME planner)
  # The planner links the project's flags privately; a static library's
  # private links are exported as link-only: their link options (none
  # outside the sanitizer build) are all a consumer gets.
  set_target_properties(coop_settings PROPERTIES EXPORT_NAME detail_build_settings)
  list(APPEND coop_exported coop_planner coop_settings)
endif()
install(TARGETS ${coop_exported} EXPORT coopTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/kinematics/include/ ${PROJECT_SOURCE_DIR}/firmware/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
        FILES_MATCHING PATTERN "*.hpp")
install(EXPORT coopTargets NAMESPACE coop:: DESTINATION ${COOP_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/coopConfig.cmake.in
                              ${CMAKE_CURRENT_BINARY_DIR}/coopConfig.cmake
                              INSTALL_DESTINATION ${COOP_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/coopConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/coopConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/coopConfigVersion.cmake
        DESTINATION ${COOP_CMAKE_DIR} COMPONENT dev)
install(FILES ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/firmware/include/coop/planner/CONVERGENCE.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT dev)
install(FILES ${PROJECT_SOURCE_DIR}/firmware/targets/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        RENAME TARGETS.md COMPONENT dev)

# Programs.
foreach(program_component coop-hub:hub coop-keygen:hub coop-robot:robot coop-plan:tools
                          coop-kin:tools coop-convergence:tools coop-scip-sim:tools
                          coop-laser-watch:tools coop-team-status:tools)
  string(REPLACE ":" ";" pc ${program_component})
  list(GET pc 0 program)
  list(GET pc 1 component)
  if(TARGET ${program})
    install(TARGETS ${program} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT ${component})
  endif()
endforeach()

# Units and configuration. Debian 12 puts units in /lib/systemd/system and
# configuration in /etc: with the prefix /usr (the packages; CPack's staging
# folder ends in /usr too) they go to <root>/lib/systemd/system and
# <root>/etc/coop; with any other prefix P to P/lib/systemd/system and
# P/etc/coop. The units are written at install time with the paths of
# that install (ExecStart=<prefix>/bin/..., the configuration's folder).
# coop_install_unit(COMPONENT TEMPLATE NAME): the unit, and the component's docs.
function(coop_install_unit component template name)
  install(CODE "
    set(coop_root \"\${CMAKE_INSTALL_PREFIX}/\")
    set(coop_shown_prefix \"\${CMAKE_INSTALL_PREFIX}\")
    if(CMAKE_INSTALL_PREFIX MATCHES \"^(.*)/usr/?$\")
      set(coop_root \"\${CMAKE_MATCH_1}/\")
      set(coop_shown_prefix /usr)   # the package's view of its own files
    endif()
    if(coop_shown_prefix STREQUAL /usr)
      set(COOP_BINDIR /usr/${CMAKE_INSTALL_BINDIR})
      set(COOP_CONFDIR /etc/coop)
      set(COOP_DOCROOT /usr/${CMAKE_INSTALL_DATADIR}/doc)
    else()
      set(COOP_BINDIR \${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR})
      set(COOP_CONFDIR \${CMAKE_INSTALL_PREFIX}/etc/coop)
      set(COOP_DOCROOT \${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/doc)
    endif()
    set(unit_dir \"\$ENV{DESTDIR}\${coop_root}lib/systemd/system\")
    message(STATUS \"Installing: \${unit_dir}/${name}\")
    configure_file(\"${template}\" \"\${unit_dir}/${name}\" @ONLY)
    file(CHMOD \"\${unit_dir}/${name}\" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  " COMPONENT ${component})
endfunction()
# coop_install_conf(COMPONENT FILE NAME): an example configuration into <root>/etc/coop.
function(coop_install_conf component file name)
  install(CODE "
    set(coop_root \"\${CMAKE_INSTALL_PREFIX}/\")
    if(CMAKE_INSTALL_PREFIX MATCHES \"^(.*)/usr/?$\")
      set(coop_root \"\${CMAKE_MATCH_1}/\")
    endif()
    set(conf_dir \"\$ENV{DESTDIR}\${coop_root}etc/coop\")
    message(STATUS \"Installing: \${conf_dir}/${name}\")
    file(MAKE_DIRECTORY \"\${conf_dir}\")
    configure_file(\"${file}\" \"\${conf_dir}/${name}\" COPYONLY)
    file(CHMOD \"\${conf_dir}/${name}\" PERMISSIONS OWNER_READ OWNER_WRITE GROUP_READ WORLD_READ)
  " COMPONENT ${component})
endfunction()

if(TARGET coop-hub)
  coop_install_unit(hub ${PROJECT_SOURCE_DIR}/hub/deploy/coop-hub.service.in coop-hub.service)
  coop_install_conf(hub ${PROJECT_SOURCE_DIR}/hub/deploy/hub.conf.example hub.conf)
  install(FILES ${PROJECT_SOURCE_DIR}/hub/README.md ${PROJECT_SOURCE_DIR}/hub/deploy/hub.conf.example
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/coop-hub COMPONENT hub)
endif()
if(TARGET coop-robot)
  coop_install_unit(robot ${PROJECT_SOURCE_DIR}/firmware/targets/linux/deploy/coop-robot.service.in
                    coop-robot.service)
  coop_install_conf(robot ${PROJECT_SOURCE_DIR}/firmware/targets/linux/deploy/robot.env.example
                    robot.env)
  install(FILES ${PROJECT_SOURCE_DIR}/firmware/targets/README.md
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/coop-robot COMPONENT robot)
endif()
