# The Debian package (scripts/package.sh runs CPack): hydroride_<version>_amd64.deb with
# the program, the libraries, headers and CMake package, share/hydroride/, the Python
# module and the manual. Its run-time dependencies are Debian package names found by
# dpkg-shlibdeps from the libraries the program and the module link; what only a project
# that builds against the package, or the plot scripts, need is recommended.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME hydroride)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "hydroride developers <hydroride@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "design tool for semi-active hydro-pneumatic suspensions of mining trucks")
set(CPACK_PACKAGE_DESCRIPTION
  "Simulates a 7-DOF mining truck on hydro-pneumatic struts over ISO 8608 roads, tunes
 its semi-active controllers and struts (NLopt, Pareto fronts, Sobol sensitivity) and fits
 damper models to bench data. The batched simulator picks its x86-64-v2, -v3 or -v4
 (AVX-512) build at run time, so the package runs on any x86-64 of the last fifteen
 years. Includes the C++ libraries and their CMake package, the Python module, the
 shipped studies and plot scripts (/usr/share/hydroride) and the manual.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # hydroride_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "python3")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
  "python3-matplotlib, python3-numpy, libeigen3-dev, libtomlplusplus-dev, nlohmann-json3-dev, libboost-dev, libnlopt-cxx-dev, libceres-dev, libopenturns-dev, libpagmo-dev")
# One install of everything (no per-component packages), from a build whose targets
# scripts/package.sh built: the test programs are not part of the package.
set(CPACK_DEB_COMPONENT_INSTALL OFF)
set(CPACK_STRIP_FILES ON)
include(CPack)
