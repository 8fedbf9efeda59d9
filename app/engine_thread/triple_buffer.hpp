#pragma once
// TripleBuffer<T>: hands the newest value from one writer thread to one reader thread (DESIGN lesson 1).
// The writer never blocks and never waits for the reader; the reader always gets the newest published value
// and skips the ones it was too slow to see. Three slots: the writer fills `back`, the reader holds `front`,
// and `middle` is the latest complete value, swapped with one atomic exchange by either side.
#include <array>
#include <atomic>

namespace cellsim::app {

template <class T>
class TripleBuffer {
public:
    // Writer side: fill back() completely (it holds a value from two publishes ago), then publish() it.
    T& back() { return slots_[back_]; }
    void publish() {
        // acq_rel: release our writes to the reader; acquire the slot the reader gave back.
        const unsigned previous = middle_.exchange(back_ | kFresh, std::memory_order_acq_rel);
        back_ = previous & kIndexMask;
    }

    // Reader side: take the newest published value if there is one; true when front() changed.
    bool refresh() {
        if ((middle_.load(std::memory_order_acquire) & kFresh) == 0) return false;
        const unsigned previous = middle_.exchange(front_, std::memory_order_acq_rel);
        front_ = previous & kIndexMask;
        return true;
    }
    // Valid until the next refresh(); before the first publish it is a default-constructed T.
    const T& front() const { return slots_[front_]; }

private:
    static constexpr unsigned kIndexMask = 3u;  // slot index in the low bits of middle_
    static constexpr unsigned kFresh = 4u;      // set by publish(), cleared when the reader takes the slot
    std::array<T, 3> slots_{};
    unsigned back_ = 0;                    // writer's slot (touched by the writer only)
    unsigned front_ = 1;                   // reader's slot (touched by the reader only)
    std::atomic<unsigned> middle_{2u};     // the slot in between, plus the fresh bit
};

}  // namespace cellsim::app
