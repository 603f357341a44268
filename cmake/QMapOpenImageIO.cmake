# cmake/QMapOpenImageIO.cmake: find OpenImageIO (Debian 12, 2.4) for the tools
# and tests. Its exported targets list /usr/include/opencv4, which Debian does
# not install without OpenCV, and CMake's generate step rejects a missing
# include directory: drop that entry after find_package. Include this file
# once per directory that links OpenImageIO::OpenImageIO.
include_guard(DIRECTORY)
find_package(OpenImageIO CONFIG REQUIRED)
foreach(_qmap_oiio_target OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  if(TARGET ${_qmap_oiio_target})
    foreach(_qmap_prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
      get_target_property(_qmap_dirs ${_qmap_oiio_target} ${_qmap_prop})
      if(_qmap_dirs)
        list(FILTER _qmap_dirs EXCLUDE REGEX "opencv4")
        set_target_properties(${_qmap_oiio_target} PROPERTIES ${_qmap_prop} "${_qmap_dirs}")
      endif()
    endforeach()
  endif()
endforeach()
