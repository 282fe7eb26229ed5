// The breadth-first ray queue of the design document §5.7, a circular buffer.
//
// It holds at most `capacity` rays waiting to be traced (the contract's queue_size); the
// ray being traced has left it, so the rays its hit spawns may take its place.
#pragma once

#include "reference/Ray.h"

#include <cstddef>
#include <vector>

namespace rt::reference {

struct QueuedRay {
    Ray ray;
    double power = 1.0; // share of the pixel this ray carries; the primary ray has 1
    int depth = 0; // 0 for the primary ray, k + 1 for a ray spawned by a ray of depth k
};

class RayQueue {
public:
    explicit RayQueue(int capacity)
        : m_slots(static_cast<std::size_t>(capacity))
    {
    }

    bool empty() const { return m_count == 0; }
    bool full() const { return m_count == m_slots.size(); }

    // Appends at the tail; the caller checks full() first (a full queue drops the ray).
    void push(const QueuedRay &ray)
    {
        m_slots[(m_head + m_count) % m_slots.size()] = ray;
        ++m_count;
    }

    // Takes the ray at the head; the caller checks empty() first.
    QueuedRay pop()
    {
        const QueuedRay ray = m_slots[m_head];
        m_head = (m_head + 1) % m_slots.size();
        --m_count;
        return ray;
    }

private:
    std::vector<QueuedRay> m_slots;
    std::size_t m_head = 0;
    std::size_t m_count = 0;
};

} // namespace rt::reference
