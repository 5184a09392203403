# skewlab_encode: frame sequences to animated files (GIF via giflib, MP4 via FFmpeg's libraries).
# Pixels in, files out: no GL, no OSMesa (render/image.hpp is plain data).
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libavutil libswscale)
find_package(GIF 5 REQUIRED)

add_library(skewlab_encode STATIC
  sequence_encoder.cpp
  gif_encoder.cpp
  mp4_encoder.cpp
  ffmpeg_api.cpp)
target_include_directories(skewlab_encode PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# FFmpeg's headers only: its libraries are opened at the first MP4 (ffmpeg_api.cpp), not linked, so a
# run that writes no MP4 does not load them.
target_include_directories(skewlab_encode SYSTEM PRIVATE ${FFMPEG_INCLUDE_DIRS})
target_compile_options(skewlab_encode PRIVATE ${FFMPEG_CFLAGS_OTHER})
target_link_libraries(skewlab_encode PUBLIC skewlab::core PRIVATE GIF::GIF ${CMAKE_DL_LIBS})
skewlab_warnings(skewlab_encode)
