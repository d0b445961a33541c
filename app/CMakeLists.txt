# The `hydroride` command: one executable, one source file per subcommand.
file(GLOB HYDRORIDE_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(hydroride ${HYDRORIDE_APP_SOURCES})
target_link_libraries(hydroride PRIVATE hydroride_optimize hydroride_uq hydroride_studies CLI11::CLI11)
