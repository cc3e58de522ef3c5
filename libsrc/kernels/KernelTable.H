#pragma once
// The kernel as the neighbour loop uses it: dW/dr / r tabulated against r^2,
// so a pair needs no square root and no virtual call.

#include "kernels/Kernel.H"

#include <vector>

namespace gsph
{

//- Tabulated W(r^2) and gradient factor F(r^2) = (dW/dr)/r, so grad_i W_ij = F * r_ij.
class KernelTable
{
public:
    //- Tabulate kernel with smoothing length h on the given number of intervals.
    KernelTable(const Kernel& kernel, scalar h, int intervals = 4096);

    //- Support radius (kernel support times h).
    scalar radius() const { return radius_; }

    //- Square of the support radius.
    scalar radiusSquared() const { return radius2_; }

    //- Gradient factor F at squared distance r2 < radiusSquared().
    scalar gradientFactor(scalar r2) const
    {
        const scalar x = r2*scale_;
        const int k = static_cast<int>(x);
        // F has a sqrt(r^2) term that the first intervals cannot interpolate.
        if (k < exactIntervals) return exactFactor(r2);
        const scalar* e = &table_[2*k];
        return e[0] + (x - k)*e[1];
    }

    //- Kernel value W at squared distance r2 < radiusSquared().
    scalar value(scalar r2) const
    {
        const scalar x = r2*scale_;
        const int k = static_cast<int>(x);
        const scalar* e = &values_[2*k];
        return e[0] + (x - k)*e[1];
    }

private:
    //- Intervals next to r = 0 evaluated exactly.
    static constexpr int exactIntervals = 8;

    //- F evaluated from the analytic kernel.
    scalar exactFactor(scalar r2) const;

    //- The analytic kernel.
    const Kernel& kernel_;
    //- Smoothing length.
    scalar h_;
    //- Support radius.
    scalar radius_;
    //- Square of the support radius.
    scalar radius2_;
    //- Intervals per unit r^2.
    scalar scale_;
    //- Pairs (value, slope) of F per interval, plus a zero pair past the end.
    std::vector<scalar> table_;
    //- Pairs (value, slope) of W per interval, plus a zero pair past the end.
    std::vector<scalar> values_;
};

} // namespace gsph
