# Debian packages from a preset's build (cpack -G DEB in build/<preset>, or
# scripts/package.sh PRESET): coop-hub, coop-robot and libcoop-dev for the
# build's architecture (amd64 from host, arm64 from aarch64, armhf from armhf).
# The components are cmake/CoopInstall.cmake's; maintainer scripts and
# conffiles lists are in cmake/debian/.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME coop)
set(CPACK_PACKAGE_VENDOR "coop")
set(CPACK_PACKAGE_CONTACT "coop maintainers <coop-maintainers@lists.example.org>")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL dev)
if(TARGET coop-hub)
  list(APPEND CPACK_COMPONENTS_ALL hub)
endif()
if(TARGET coop-robot)
  list(APPEND CPACK_COMPONENTS_ALL robot)
endif()
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://github.com/coop-robotics/coop")
set(CPACK_DEBIAN_PACKAGE_CONTROL_STRICT_PERMISSION ON)

# The target's Debian architecture.
if(CMAKE_CROSSCOMPILING)
  if(CMAKE_SYSTEM_PROCESSOR STREQUAL aarch64)
    set(coop_deb_arch arm64)
  elseif(CMAKE_SYSTEM_PROCESSOR MATCHES "^arm")
    set(coop_deb_arch armhf)
  else()
    set(coop_deb_arch ${CMAKE_SYSTEM_PROCESSOR})
  endif()
  # dpkg-shlibdeps cannot read foreign binaries: the libraries they link, by hand.
  set(coop_deb_runtime "libc6 (>= 2.34), libgcc-s1 (>= 3.0), libstdc++6 (>= 12)")
  set(coop_deb_sodium "libsodium23 (>= 1.0.18)")
else()
  execute_process(COMMAND dpkg --print-architecture OUTPUT_VARIABLE coop_deb_arch
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
  set(coop_deb_runtime "")
  set(coop_deb_sodium "")
endif()
set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE ${coop_deb_arch})

set(coop_deb ${PROJECT_SOURCE_DIR}/cmake/debian)
# Each package's copyright and changelog (lintian: both required).
file(READ ${coop_deb}/changelog.Debian.in coop_changelog)
string(REPLACE "@VERSION@" "${PROJECT_VERSION}-1" coop_changelog "${coop_changelog}")
foreach(pkg coop-hub coop-robot libcoop-dev)
  set(dir ${CMAKE_BINARY_DIR}/packaging/${pkg})
  file(MAKE_DIRECTORY ${dir})
  string(REPLACE "@PACKAGE@" "${pkg}" text "${coop_changelog}")
  file(WRITE ${dir}/changelog.Debian "${text}")
  # gzip -9n: reproducible (no name, no time stamp), as lintian asks.
  execute_process(COMMAND gzip -9nf ${dir}/changelog.Debian)
endforeach()
foreach(pc hub:coop-hub robot:coop-robot dev:libcoop-dev)
  string(REPLACE ":" ";" pc ${pc})
  list(GET pc 0 component)
  list(GET pc 1 pkg)
  install(FILES ${coop_deb}/copyright ${CMAKE_BINARY_DIR}/packaging/${pkg}/changelog.Debian.gz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg} COMPONENT ${component})
endforeach()

set(CPACK_DEBIAN_HUB_PACKAGE_NAME coop-hub)
set(CPACK_DEBIAN_HUB_FILE_NAME DEB-DEFAULT)
set(CPACK_COMPONENT_HUB_DESCRIPTION
    "negotiation hub of a coop robot team\nThe hub of coop, a cooperative controller for robot arms that carry one\nobject together: it averages the robots' proposals of the object pose\n(authenticated UDP, HMAC-SHA-512-256) and sends the team's agreement back,\nwith the obstacles a Hokuyo laser scanner sees. Includes coop-keygen for\nthe team's pre-shared key and a hardened systemd unit.")
set(CPACK_DEBIAN_HUB_PACKAGE_SECTION net)
set(CPACK_DEBIAN_HUB_PACKAGE_DEPENDS "adduser")
if(coop_deb_runtime)
  string(APPEND CPACK_DEBIAN_HUB_PACKAGE_DEPENDS ", ${coop_deb_runtime}, ${coop_deb_sodium}")
endif()
set(CPACK_DEBIAN_HUB_PACKAGE_CONTROL_EXTRA
    ${coop_deb}/coop-hub/postinst ${coop_deb}/coop-hub/prerm ${coop_deb}/coop-hub/postrm
    ${coop_deb}/coop-hub/conffiles)

set(CPACK_DEBIAN_ROBOT_PACKAGE_NAME coop-robot)
set(CPACK_DEBIAN_ROBOT_FILE_NAME DEB-DEFAULT)
set(CPACK_COMPONENT_ROBOT_DESCRIPTION
    "robot node of a coop robot team\nOne robot of coop, a cooperative controller for robot arms that carry one\nobject together: every cycle it plans its own optimum (LocalOptim), sends\nthe object pose of that optimum to the hub and re-plans under the team's\nagreement (GroupOptim). This node runs against a kinematic stand-in of\nthe arm. Includes its systemd unit.")
set(CPACK_DEBIAN_ROBOT_PACKAGE_SECTION misc)
set(CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS "adduser")
if(coop_deb_runtime)
  string(APPEND CPACK_DEBIAN_ROBOT_PACKAGE_DEPENDS ", ${coop_deb_runtime}, ${coop_deb_sodium}")
endif()
set(CPACK_DEBIAN_ROBOT_PACKAGE_CONTROL_EXTRA
    ${coop_deb}/coop-robot/postinst ${coop_deb}/coop-robot/prerm ${coop_deb}/coop-robot/postrm
    ${coop_deb}/coop-robot/conffiles)

set(CPACK_DEBIAN_DEV_PACKAGE_NAME libcoop-dev)
set(CPACK_DEBIAN_DEV_FILE_NAME DEB-DEFAULT)
set(CPACK_COMPONENT_DEV_DESCRIPTION
    "heap-free cooperative multi-arm planner (C++17 headers, library)\ncoop's fixed-size, heap-free planner for teams of robot arms that carry one\nobject together (LocalOptim, GroupOptim, the agreement on the object pose,\nobstacle avoidance), the Panda kinematics, the wire format and the robot\nnode, for firmware and Linux programs: find_package(coop) gives\ncoop::kinematics, coop::firmware and coop::planner.")
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS "libeigen3-dev (>= 3.3)")
set(CPACK_DEBIAN_DEV_PACKAGE_SHLIBDEPS OFF)

include(CPack)
