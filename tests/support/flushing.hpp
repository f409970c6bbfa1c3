// Tangled from lit/interval.nw by notangle; do not edit: edit lit/interval.nw and run make tangle.
#line 3121 "lit/interval.nw"
// tests/support/flushing.hpp — run code as a caller with flush-to-zero and denormals-are-zero set.
#pragma once
#if defined(__x86_64__) && defined(__SSE2_MATH__)
#include <xmmintrin.h>
#endif

namespace verimob::test {
// <<Set flush-to-zero and denormals-are-zero for a block>>
#line 3133 "lit/interval.nw"
// FTZ and DAZ for the lifetime of the object; run(op) calls op and counts the calls after
// which the caller's bits were not set any more.
#if defined(__x86_64__) && defined(__SSE2_MATH__)
class Flushing {
public:
    Flushing() : saved_(_mm_getcsr()) { _mm_setcsr(saved_ | kBits); }
    ~Flushing() { _mm_setcsr(saved_); }
    Flushing(const Flushing&) = delete;
    Flushing& operator=(const Flushing&) = delete;
    template <class Op> auto run(Op op) {
        auto result = op();
        if ((_mm_getcsr() & kBits) != kBits) ++lost_;
        return result;
    }
    int lost() const { return lost_; }
    static constexpr unsigned kBits = 0x8040u;             // FTZ | DAZ
private:
    unsigned saved_;
    int lost_ = 0;
};
#else
struct Flushing {                                          // no flush bits on this machine
    template <class Op> auto run(Op op) { return op(); }
    int lost() const { return 0; }
};
#endif
#line 3129 "lit/interval.nw"
}  // namespace verimob::test
