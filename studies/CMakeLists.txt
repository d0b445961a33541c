# hydroride::studies: study and data files (TOML, CSV) turned into validated core types.
# Every user-supplied value is checked here, where it enters, with the key in the message.
set(HYDRORIDE_EMBEDDED_CPP ${CMAKE_CURRENT_BINARY_DIR}/embedded_reference_truck.cpp)
add_custom_command(OUTPUT ${HYDRORIDE_EMBEDDED_CPP}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${HYDRORIDE_REFERENCE_TRUCK} -DOUTPUT=${HYDRORIDE_EMBEDDED_CPP}
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  DEPENDS ${HYDRORIDE_REFERENCE_TRUCK} ${PROJECT_SOURCE_DIR}/cmake/embed_text.cmake
  COMMENT "Embedding the reference truck")
file(GLOB HYDRORIDE_STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hydroride_studies ${HYDRORIDE_STUDIES_SOURCES} ${HYDRORIDE_EMBEDDED_CPP})
add_library(hydroride::studies ALIAS hydroride_studies)
target_include_directories(hydroride_studies PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(hydroride_studies PUBLIC hydroride_core tomlplusplus::tomlplusplus
  nlohmann_json::nlohmann_json)
target_link_libraries(hydroride_studies PRIVATE Boost::headers)
# The generated version header (cmake/build_version.cmake), for studies/src/version.cpp.
include(${PROJECT_SOURCE_DIR}/cmake/build_version.cmake)
target_include_directories(hydroride_studies PRIVATE ${PROJECT_BINARY_DIR}/generated)
