// A program of another project linked against an installed granularSPH: the
// Wendland kernel's partition of unity on a square lattice, h = 2.2 spacings (sum_j W_ij V_j =
// 1 within 1e-3, verification.md), read from a dictionary the way the
// applications read theirs; exit 0 when it holds.

#include "io/Dictionary.H"
#include "kernels/Kernel.H"

#include <cmath>
#include <iostream>

int main()
{
    const gsph::Dictionary dict = gsph::Dictionary::readString("kernel wendlandC2;\nhFactor 2.2;\n", "kernelSum");
    const auto kernel = gsph::Kernel::create(dict.get<std::string>("kernel"), "kernelSum");
    const double dx = 0.01;
    const double h = dict.get<double>("hFactor")*dx;
    double sum = 0;
    const int kmax = gsph::dim == 3 ? 10 : 0;
    for (int i = -10; i <= 10; ++i)
    {
        for (int j = -10; j <= 10; ++j)
        {
            for (int k = -kmax; k <= kmax; ++k)
            {
                gsph::Vector r = gsph::Vector::Zero();
                r[0] = i*dx;
                r[1] = j*dx;
                if (gsph::dim == 3) r[gsph::dim - 1] = k*dx;
                sum += kernel->value(r.norm(), h)*std::pow(dx, gsph::dim);
            }
        }
    }
    std::cout << "sum of W V over the lattice: " << sum << " (dimension " << gsph::dim << ")\n";
    return std::abs(sum - 1) < 1e-3 ? 0 : 1;
}
