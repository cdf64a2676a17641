// LeakSanitizer suppressions for sgview, built in so that they apply however it is run in a
// -DSG_SANITIZE=ON build. Unused otherwise.
//
// Mesa's GLX and its software driver keep per-process allocations (the driver's configuration
// strings, screen and visual lists, LLVM's compiled shader state) until the process ends, and
// libX11 and GLFW's X11 code keep theirs. Each pattern names a library, so a stack through our
// own code alone is still reported. Clang's runtime can match them only while the driver is
// still loaded when it reports: glfw_window.cpp's pinGlDriver() keeps it loaded under either
// compiler's AddressSanitizer (GCC's __SANITIZE_ADDRESS__, clang's
// __has_feature(address_sanitizer)), so that a sanitizer build's sgview run by hand is quiet too;
// the viewer tests preload the driver as well (tests/viewer/CMakeLists.txt).
extern "C" const char* __lsan_default_suppressions();

extern "C" const char* __lsan_default_suppressions() {
    return "leak:libGLX_mesa.so\n"
           "leak:libGLX.so\n"
           "leak:libGL.so\n"
           "leak:libGLdispatch.so\n"
           "leak:swrast_dri.so\n"
           "leak:libgallium\n"
           "leak:libLLVM\n"
           "leak:libX11.so\n"
           "leak:libxcb.so\n"
           "leak:libglfw.so\n";
}
