#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace magbench {

/// An append-only array in fixed chunks of 2^kChunkBits elements: growing it never moves what is
/// there (a std::vector doubling 100 MB stalls its thread for a tenth of a second), and reading
/// element i is two loads. For the plot traces of a long session.
template <typename T, std::size_t kChunkBits = 16> class ChunkedArray
{
public:
    static constexpr std::size_t kChunk = std::size_t(1) << kChunkBits;

    void push_back(const T& value)
    {
        if (m_size == m_chunks.size() * kChunk)
            m_chunks.push_back(std::make_unique<T[]>(kChunk));
        (*this)[m_size++] = value;
    }
    /// Empties it and gives the memory back.
    void clear()
    {
        m_chunks.clear();
        m_size = 0;
    }

    std::size_t size() const { return m_size; }
    bool empty() const { return m_size == 0; }
    const T& operator[](std::size_t i) const { return m_chunks[i >> kChunkBits][i & (kChunk - 1)]; }
    T& operator[](std::size_t i) { return m_chunks[i >> kChunkBits][i & (kChunk - 1)]; }
    const T& front() const { return (*this)[0]; }
    const T& back() const { return (*this)[m_size - 1]; }

    /// In ascending values over [begin, end): the first index whose value is not below v (as
    /// std::lower_bound), and the first whose value is above v (as std::upper_bound).
    std::size_t lowerBound(std::size_t begin, std::size_t end, const T& v) const
    {
        return partition(begin, end, [&](const T& x) { return x < v; });
    }
    std::size_t upperBound(std::size_t begin, std::size_t end, const T& v) const
    {
        return partition(begin, end, [&](const T& x) { return !(v < x); });
    }

private:
    /// The first index in [begin, end) where `before` stops holding (it holds on a prefix).
    template <typename Before>
    std::size_t partition(std::size_t begin, std::size_t end, Before before) const
    {
        while (begin < end) {
            const std::size_t mid = begin + (end - begin) / 2;
            if (before((*this)[mid]))
                begin = mid + 1;
            else
                end = mid;
        }
        return begin;
    }

    std::vector<std::unique_ptr<T[]>> m_chunks;
    std::size_t m_size = 0;
};

} // namespace magbench
