#pragma once
// The processor part of the halo: copies of other ranks' particles near this
// rank's subdomain, and of this rank's particles for theirs. A copy is its
// source seen through a reflection and a shift (x' = S x + b) exactly as a
// periodic or mirror copy is (Halo builds all three in one pass), so the same
// copies serve processor boundaries that are also periodic or symmetry
// planes. exchange() refreshes the copies of one field: the sender maps each
// value, the receiver writes them after its own local copies.

#include "core/Dimension.H"
#include "parallel/Communicator.H"

#include <type_traits>
#include <vector>

namespace gsph
{

//- The copies this rank sends to and receives from each neighbouring rank.
class ProcessorHalo
{
public:
    //- What one copy sent to a rank is: its source and how it is seen there.
    struct Copy
    {
        //- Index of the real source particle.
        int source;
        //- Reflection signs.
        Vector signs;
        //- Shift after the reflection.
        Vector offset;
    };

    //- No neighbouring rank.
    ProcessorHalo() = default;

    //- The copies to send to each rank (outgoing[r], empty for most); the
    //- counts are exchanged with every rank (collective).
    ProcessorHalo(std::vector<std::vector<Copy>> outgoing, const Communicator& comm);

    //- Number of copies received.
    size_t received() const { return received_; }

    //- Refresh the received copies of field, written from index first on,
    //- each sent value being map(value, copy); skip(k) says whether received
    //- copy k keeps its value. Collective among the neighbours.
    template<class T, class Map, class Skip>
    void exchange(std::vector<T>& field, size_t first, Map&& map, Skip&& skip) const
    {
        if (ranks_.empty()) return;
        constexpr size_t width = doubles<T>();
        for (size_t k = 0; k < ranks_.size(); ++k)
        {
            std::vector<double>& buffer = send_[k];
            buffer.resize(outgoing_[k].size()*width);
            double* out = buffer.data();
            for (const Copy& c : outgoing_[k])
            {
                pack(map(field[c.source], c), out);
                out += width;
            }
            receive_[k].resize(incoming_[k]*width);
        }
        comm_->exchange(ranks_, send_, receive_);
        size_t copy = 0;
        for (size_t k = 0; k < ranks_.size(); ++k)
        {
            const double* in = receive_[k].data();
            for (size_t c = 0; c < incoming_[k]; ++c, ++copy, in += width)
            {
                if (!skip(copy)) unpack(in, field[first + copy]);
            }
        }
    }

private:
    //- Doubles per value of type T.
    template<class T>
    static constexpr size_t doubles()
    {
        if constexpr (std::is_arithmetic_v<T>) return 1;
        else return static_cast<size_t>(T::SizeAtCompileTime);
    }

    //- Write a number as one double.
    template<class T>
    static std::enable_if_t<std::is_arithmetic_v<T>> pack(T value, double* out) { *out = static_cast<double>(value); }

    //- Write a vector or tensor as its doubles.
    template<class T>
    static std::enable_if_t<!std::is_arithmetic_v<T>> pack(const T& value, double* out)
    {
        for (Eigen::Index k = 0; k < value.size(); ++k) out[k] = value.data()[k];
    }

    //- Read a number.
    template<class T>
    static std::enable_if_t<std::is_arithmetic_v<T>> unpack(const double* in, T& value) { value = static_cast<T>(*in); }

    //- Read a vector or tensor.
    template<class T>
    static std::enable_if_t<!std::is_arithmetic_v<T>> unpack(const double* in, T& value)
    {
        for (Eigen::Index k = 0; k < value.size(); ++k) value.data()[k] = in[k];
    }

    //- The communicator.
    const Communicator* comm_ = nullptr;
    //- The neighbouring ranks, ascending.
    std::vector<int> ranks_;
    //- The copies sent to each neighbour.
    std::vector<std::vector<Copy>> outgoing_;
    //- Number of copies received from each neighbour.
    std::vector<size_t> incoming_;
    //- Total received.
    size_t received_ = 0;
    //- Send buffers, reused.
    mutable std::vector<std::vector<double>> send_;
    //- Receive buffers, reused.
    mutable std::vector<std::vector<double>> receive_;
};

} // namespace gsph
