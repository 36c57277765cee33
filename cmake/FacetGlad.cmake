# glad is generated at configure/build time by Debian's python3-glad from its bundled
# Khronos XML (--reproducible: never touches the network). GL is loaded through glad, and so
# is EGL (glad's loader dlopens libEGL, so a machine without EGL gets an error, not a crash).
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(FACET_GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
set(FACET_GLAD_EXTENSIONS
  GL_KHR_debug GL_ARB_texture_filter_anisotropic GL_EXT_texture_filter_anisotropic
  EGL_EXT_platform_base EGL_EXT_platform_device EGL_EXT_device_base EGL_EXT_device_enumeration
  EGL_EXT_device_query EGL_MESA_platform_surfaceless EGL_KHR_create_context
  EGL_KHR_surfaceless_context EGL_KHR_no_config_context EGL_EXT_device_drm)
list(JOIN FACET_GLAD_EXTENSIONS "," _glad_ext)
set(_glad_outputs ${FACET_GLAD_DIR}/src/gl.c ${FACET_GLAD_DIR}/src/egl.c
                  ${FACET_GLAD_DIR}/include/glad/gl.h ${FACET_GLAD_DIR}/include/glad/egl.h)
add_custom_command(
  OUTPUT ${_glad_outputs}
  COMMAND ${GLAD_EXECUTABLE} --api gl:core=4.5,egl=1.5 --extensions ${_glad_ext}
          --out-path ${FACET_GLAD_DIR} --reproducible --quiet c --loader
  COMMENT "Generating glad (GL 4.5 core + EGL 1.5)"
  VERBATIM)
add_library(facet_glad STATIC ${FACET_GLAD_DIR}/src/gl.c ${FACET_GLAD_DIR}/src/egl.c)
target_include_directories(facet_glad SYSTEM PUBLIC ${FACET_GLAD_DIR}/include)
target_link_libraries(facet_glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(facet_glad PROPERTIES POSITION_INDEPENDENT_CODE ON)
