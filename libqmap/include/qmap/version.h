// Versions, for a renderer's --version: libqmap's own, and the version of the
// project it was built in (povray-qmap's when built in its superbuild;
// libqmap's own when built alone).
#pragma once

namespace qmap {

const char* version();         // libqmap's, e.g. "0.1.0"
const char* projectVersion();  // the enclosing project's, e.g. "0.1.0"

}  // namespace qmap
