// Test support: runs a function under a small file size limit (RLIMIT_FSIZE), the way to make a
// write fail half way, as a full disk would, without filling one. SIGXFSZ is ignored meanwhile,
// so the write fails with EFBIG ("File too large") instead of killing the test.
#pragma once

#include <sys/resource.h>

#include <csignal>

#include <gtest/gtest.h>

namespace sg::test {

template <typename F>
void withFileSizeLimit(rlim_t bytes, F&& f) {
    rlimit old{};
    ASSERT_EQ(getrlimit(RLIMIT_FSIZE, &old), 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = old;
    small.rlim_cur = bytes;
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &small), 0);
    f();
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, previous);
}

}  // namespace sg::test
