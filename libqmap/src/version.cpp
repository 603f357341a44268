// Versions (qmap/version.h), from CMake (libqmap/CMakeLists.txt).
#include <qmap/version.h>

#ifndef QMAP_LIBRARY_VERSION
#define QMAP_LIBRARY_VERSION "unknown"
#endif
#ifndef QMAP_ENCLOSING_PROJECT_VERSION
#define QMAP_ENCLOSING_PROJECT_VERSION QMAP_LIBRARY_VERSION
#endif

namespace qmap {

const char* version() { return QMAP_LIBRARY_VERSION; }
const char* projectVersion() { return QMAP_ENCLOSING_PROJECT_VERSION; }

}  // namespace qmap
