// Counts global operator new calls in this test binary (test_alloc_counter.cpp replaces it).
#pragma once
#include <atomic>
#include <cstddef>

namespace tcsim::test {
extern std::atomic<std::size_t> g_new_calls;
}
