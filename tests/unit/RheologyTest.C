// Unit tests of the rheologies and stress treatments (verification.md,
// "Building blocks": Rheology). Models are built as a case builds them, from
// dictionary text through gsph::Rheology::create and
// gsph::StressTreatment::create. References from the mu(I) law itself
// (Jop, Forterre & Pouliquen 2006): mu(I) = mu_s + (mu_2 - mu_s)/(1 + I_0/I),
// I = d |gammaDot| / sqrt(p/rho_I), so mu -> mu_s (I -> 0), mu -> mu_2
// (I -> infinity), mu(I_0) = (mu_s + mu_2)/2; eta = mu p / |gammaDot| (muI)
// or mu p / sqrt(|gammaDot|^2 + alpha_r^2) (regularised, Chauchat & Medale 2014).

#include "rheology/FrictionLaw.H"
#include "rheology/MuI.H"
#include "rheology/MuIRegularised.H"
#include "rheology/Newtonian.H"
#include "rheology/Rheology.H"
#include "stressTreatment/ElastoPlastic.H"
#include "stressTreatment/StressRelaxation.H"
#include "stressTreatment/StressTreatment.H"
#include "stressTreatment/ViscosityCap.H"

#include "core/FatalError.H"
#include "io/Dictionary.H"
#include "particles/ParticleSet.H"

#include "ExpectError.H"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <vector>

// Everything in its own namespace: the unit tests compile as a unity build.
namespace rheologyTest
{

namespace
{

using gsph::Dictionary;
using gsph::dim;
using gsph::FatalError;
using gsph::ParticleSet;
using gsph::Rheology;
using gsph::scalar;
using gsph::StressInputs;
using gsph::StressTreatment;
using gsph::Tensor;
using gsph::test::expectError;

//- The study's grains (method.md): glass beads, d = 1.15 mm, angles 20.9 and 32.76 degrees.
const std::string grainCoeffs =
    "d 1.15e-3; rhoS 2500; phi 0.62; I0 0.279; thetaS 20.9; theta2 32.76;";

//- A rheologyProperties text for model with the given coefficients and extra top-level text.
std::string rheologyText(const std::string& model, const std::string& coeffs, const std::string& extra = "")
{
    return "rheology " + model + "; " + model + "Coeffs { " + coeffs + " } " + extra;
}

std::string regularisedText(const std::string& density = "grain", const std::string& extra = "")
{
    return rheologyText
    (
        "muIRegularised",
        grainCoeffs + " alphaR 1e-6; inertialNumberDensity " + density + ";",
        extra
    );
}

std::string muIText(const std::string& extra = "")
{
    return rheologyText("muI", grainCoeffs + " inertialNumberDensity grain;", extra);
}

std::unique_ptr<Rheology> build(const std::string& text)
{
    return Rheology::create(Dictionary::readString(text, "constant/rheologyProperties"));
}

scalar degrees(scalar angle) { return std::tan(angle*M_PI/180); }

//- The strain rate that gives inertial number I at pressure p for grain density rhoI.
scalar strainRateFor(scalar I, scalar p, scalar d, scalar rhoI)
{
    return I*std::sqrt(p/rhoI)/d;
}

// ---- mu(I) law -------------------------------------------------------------

TEST(Rheology, FrictionAnglesAreTangents)
{
    const auto r = build(regularisedText());
    EXPECT_EQ(r->name(), "muIRegularised");
    EXPECT_TRUE(r->frictional());
    EXPECT_DOUBLE_EQ(r->staticFriction(), degrees(20.9));
    const auto& law = dynamic_cast<const gsph::MuIRegularised&>(*r).law();
    EXPECT_DOUBLE_EQ(law.muS(), degrees(20.9));
    EXPECT_DOUBLE_EQ(law.mu2(), degrees(32.76));
    EXPECT_DOUBLE_EQ(law.I0(), 0.279);
    EXPECT_DOUBLE_EQ(law.d(), 1.15e-3);
    EXPECT_DOUBLE_EQ(dynamic_cast<const gsph::MuIRegularised&>(*r).alphaR(), 1e-6);

    // The same law given as coefficients (written to 17 digits) gives the same mu.
    char coeffs[256];
    std::snprintf
    (
        coeffs, sizeof coeffs,
        "d 1.15e-3; rhoS 2500; phi 0.62; I0 0.279; muS %.17g; mu2 %.17g; alphaR 1e-6; "
        "inertialNumberDensity grain;",
        degrees(20.9), degrees(32.76)
    );
    const auto byValue = build(rheologyText("muIRegularised", coeffs));
    for (const scalar gd : {0.0, 0.1, 3.0, 100.0})
    {
        EXPECT_DOUBLE_EQ(byValue->friction(gd, 500), r->friction(gd, 500));
    }
}

TEST(Rheology, FrictionLimitsAndMidpoint)
{
    for (const std::string& text : {regularisedText(), muIText()})
    {
        const auto r = build(text);
        const scalar muS = degrees(20.9);
        const scalar mu2 = degrees(32.76);
        for (const scalar p : {1.0, 250.0, 1e4})
        {
            // I -> 0: mu -> mu_s (first-order: mu - mu_s ~ (mu_2 - mu_s) I / I_0).
            const scalar small = strainRateFor(1e-9, p, 1.15e-3, 2500);
            EXPECT_NEAR(r->friction(small, p), muS, 1e-8);
            EXPECT_DOUBLE_EQ(r->friction(0, p), muS);
            // I -> infinity: mu -> mu_2 (mu_2 - mu ~ (mu_2 - mu_s) I_0 / I).
            const scalar large = strainRateFor(1e9, p, 1.15e-3, 2500);
            EXPECT_NEAR(r->friction(large, p), mu2, 1e-8);
            // mu(I_0) = (mu_s + mu_2)/2.
            const scalar atI0 = strainRateFor(0.279, p, 1.15e-3, 2500);
            EXPECT_NEAR(r->inertialNumber(atI0, p), 0.279, 1e-12);
            EXPECT_NEAR(r->friction(atI0, p), 0.5*(muS + mu2), 1e-12);
        }
        // p = 0 with motion: I infinite, mu = mu_2; no motion, no pressure: mu_s.
        EXPECT_DOUBLE_EQ(r->friction(1.0, 0), mu2);
        EXPECT_DOUBLE_EQ(r->friction(0, 0), muS);
    }
}

// mu(I) between the limits follows the formula, monotonically increasing in I.
TEST(Rheology, FrictionFollowsTheLaw)
{
    const auto r = build(regularisedText());
    const scalar muS = degrees(20.9);
    const scalar mu2 = degrees(32.76);
    std::mt19937 random(3);
    std::uniform_real_distribution<scalar> logI(-6, 3);
    std::uniform_real_distribution<scalar> logP(-2, 5);
    for (int k = 0; k < 200; ++k)
    {
        const scalar I = std::pow(10.0, logI(random));
        const scalar p = std::pow(10.0, logP(random));
        const scalar gd = strainRateFor(I, p, 1.15e-3, 2500);
        EXPECT_NEAR(r->inertialNumber(gd, p), I, 1e-12*I);
        EXPECT_NEAR(r->friction(gd, p), muS + (mu2 - muS)/(1 + 0.279/I), 1e-12);
        EXPECT_LT(r->friction(gd, p), r->friction(1.01*gd, p));
    }
}

// inertialNumberDensity bulk uses rho_I = phi rho_s: I_bulk = sqrt(phi) I_grain.
TEST(Rheology, BulkInertialNumberDensityScalesBySqrtPhi)
{
    const auto grain = build(regularisedText("grain"));
    const auto bulk = build(regularisedText("bulk"));
    const auto& grainLaw = dynamic_cast<const gsph::MuIRegularised&>(*grain).law();
    const auto& bulkLaw = dynamic_cast<const gsph::MuIRegularised&>(*bulk).law();
    EXPECT_DOUBLE_EQ(grainLaw.inertialDensity(), 2500);
    EXPECT_DOUBLE_EQ(bulkLaw.inertialDensity(), 0.62*2500);
    for (const scalar gd : {0.01, 1.0, 50.0})
    {
        for (const scalar p : {10.0, 1000.0})
        {
            EXPECT_NEAR(bulk->inertialNumber(gd, p), std::sqrt(0.62)*grain->inertialNumber(gd, p),
                        1e-12*grain->inertialNumber(gd, p));
        }
    }
    // Unknown choice is an error listing the valid ones.
    expectError([] { build(regularisedText("solid")); }, {"solid", "grain", "bulk"});
}

// ---- viscosity -------------------------------------------------------------

// The regularised eta is finite at |gammaDot| = 0 (= mu_s p / alpha_r) and at
// p = 0 (= 0), and never NaN for p < 0 (clipped to 0).
TEST(Rheology, RegularisedViscosityIsFinite)
{
    const auto r = build(regularisedText());
    const scalar muS = degrees(20.9);
    const scalar alpha = 1e-6;
    for (const scalar p : {1.0, 1e3, 1e5})
    {
        const scalar eta = r->viscosity(0, p, 1550);
        EXPECT_TRUE(std::isfinite(eta));
        EXPECT_NEAR(eta, muS*p/alpha, 1e-12*muS*p/alpha);
    }
    for (const scalar gd : {0.0, 1e-8, 1.0, 1e3})
    {
        EXPECT_EQ(r->viscosity(gd, 0, 1550), 0);
        for (const scalar p : {-1e-12, -1.0, -1e6})
        {
            const scalar eta = r->viscosity(gd, p, 1550);
            EXPECT_FALSE(std::isnan(eta)) << "gd " << gd << " p " << p;
            EXPECT_EQ(eta, 0) << "negative pressure is clipped to zero";
            EXPECT_FALSE(std::isnan(r->friction(gd, p)));
            EXPECT_FALSE(std::isnan(r->inertialNumber(gd, p)));
            EXPECT_GE(r->inertialNumber(gd, p), 0);
        }
    }
    // General value: mu(I) p / sqrt(gd^2 + alpha^2).
    for (const scalar gd : {1e-7, 1e-3, 2.0})
    {
        const scalar p = 800;
        EXPECT_NEAR(r->viscosity(gd, p, 1550), r->friction(gd, p)*p/std::sqrt(gd*gd + alpha*alpha),
                    1e-12*r->viscosity(gd, p, 1550));
    }
}

// muI: eta |gammaDot| = mu(I) p exactly (the frictional stress), infinite at
// rest under pressure, zero without pressure, no NaN for p < 0.
TEST(Rheology, MuIViscosityGivesFrictionalStress)
{
    const auto r = build(muIText());
    EXPECT_EQ(r->name(), "muI");
    std::mt19937 random(5);
    std::uniform_real_distribution<scalar> logG(-4, 3);
    std::uniform_real_distribution<scalar> logP(-1, 5);
    for (int k = 0; k < 100; ++k)
    {
        const scalar gd = std::pow(10.0, logG(random));
        const scalar p = std::pow(10.0, logP(random));
        const scalar stress = r->viscosity(gd, p, 1550)*gd;
        EXPECT_NEAR(stress, r->friction(gd, p)*p, 1e-12*stress);
    }
    EXPECT_TRUE(std::isinf(r->viscosity(0, 100, 1550)));
    EXPECT_EQ(r->viscosity(1.0, 0, 1550), 0);
    EXPECT_EQ(r->viscosity(1.0, -50, 1550), 0);
    EXPECT_EQ(r->viscosity(0, -50, 1550), 0);
}

TEST(Rheology, NewtonianViscosity)
{
    const auto r = build(rheologyText("newtonian", "nu 1e-3;"));
    EXPECT_EQ(r->name(), "newtonian");
    EXPECT_FALSE(r->frictional());
    EXPECT_DOUBLE_EQ(r->viscosity(5, 100, 1000), 1.0);
    EXPECT_DOUBLE_EQ(r->viscosity(0, -100, 998), 0.998);
}

// ---- errors ----------------------------------------------------------------

TEST(Rheology, Mu2BelowMuSIsFatal)
{
    expectError
    (
        [] { build(rheologyText("muIRegularised",
            "d 1e-3; rhoS 2500; I0 0.3; thetaS 30; theta2 20; alphaR 1e-4; inertialNumberDensity grain;")); },
        {"mu2 > muS", "theta2"}
    );
    expectError
    (
        [] { build(rheologyText("muI",
            "d 1e-3; rhoS 2500; I0 0.3; muS 0.5; mu2 0.5; inertialNumberDensity grain;")); },
        {"mu2 > muS", "mu2"}
    );
    // Both muS and thetaS, or neither: an error naming both keys.
    expectError
    (
        [] { build(rheologyText("muI",
            "d 1e-3; rhoS 2500; I0 0.3; muS 0.3; thetaS 20; mu2 0.6; inertialNumberDensity grain;")); },
        {"muS", "thetaS"}
    );
}

// A misspelt key next to the right ones is caught with a suggestion.
TEST(Rheology, ExtraMisspeltKeySuggestsTheRightOne)
{
    expectError
    (
        [] { build(rheologyText("muIRegularised", grainCoeffs + " alphaR 1e-6; alphar 1e-5; inertialNumberDensity grain;")); },
        {"alphar", "did you mean 'alphaR'"}
    );
    expectError
    (
        [] { build(rheologyText("muI", grainCoeffs + " inertialNumberDensity grain; I_0 0.3;")); },
        {"I_0", "did you mean 'I0'"}
    );
}

// The typo a user actually makes: 'alphar' written instead of 'alphaR'. The
// error should name the misspelt key and suggest the right one (as
// Dictionary::checkKeys does), not only report alphaR as missing.
TEST(Rheology, MisspeltKeyInsteadOfTheRightOneSuggestsIt)
{
    expectError
    (
        [] { build(rheologyText("muIRegularised", grainCoeffs + " alphar 1e-6; inertialNumberDensity grain;")); },
        {"alphar", "did you mean 'alphaR'"}
    );
}

TEST(Rheology, UnknownRheologyListsValidNames)
{
    try
    {
        build(rheologyText("muOfI", grainCoeffs));
        ADD_FAILURE() << "no FatalError for an unknown rheology";
    }
    catch (const FatalError& error)
    {
        const std::string message = error.what();
        EXPECT_NE(message.find("muOfI"), std::string::npos) << message;
        for (const std::string& name : Rheology::Selector::names())
        {
            EXPECT_NE(message.find(name), std::string::npos) << message << "\nlacks " << name;
        }
        for (const char* name : {"muI", "muIRegularised", "newtonian"})
        {
            EXPECT_NE(message.find(name), std::string::npos) << message << "\nlacks " << name;
        }
    }
    expectError([] { build("rheology muI;"); }, {"muICoeffs"});
}

// ---- stress treatments -----------------------------------------------------

//- Build the treatment from the same rheologyProperties text.
std::unique_ptr<StressTreatment> treatmentFor(const std::string& text, const Rheology& rheology)
{
    return StressTreatment::create
    (
        Dictionary::readString(text, "constant/rheologyProperties"), rheology, 1550, 30
    );
}

TEST(StressTreatment, FrictionalRheologyNeedsAnExplicitTreatment)
{
    for (const std::string& text : {regularisedText(), muIText()})
    {
        const auto r = build(text);
        expectError([&] { treatmentFor(text, *r); }, {"stressTreatment", r->name()});
    }
    // A Newtonian fluid defaults to viscosityCap without a cap.
    const std::string newtonian = rheologyText("newtonian", "nu 1e-3;");
    const auto r = build(newtonian);
    const auto t = treatmentFor(newtonian, *r);
    EXPECT_EQ(t->name(), "viscosityCap");
    EXPECT_FALSE(t->boundsViscosity());
}

TEST(StressTreatment, UnboundedMuINeedsEtaMax)
{
    const std::string noCap = muIText("stressTreatment viscosityCap; viscosityCapCoeffs { }");
    const auto r = build(noCap);
    expectError([&] { treatmentFor(noCap, *r); }, {"etaMax", "muI"});

    const std::string capped = muIText("stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 50; }");
    const auto t = treatmentFor(capped, *r);
    EXPECT_TRUE(t->boundsViscosity());
    EXPECT_DOUBLE_EQ(dynamic_cast<const gsph::ViscosityCap&>(*t).etaMax(), 50);

    // The regularised law is finite at rest: no cap is required.
    const std::string regularised = regularisedText("grain", "stressTreatment viscosityCap; viscosityCapCoeffs { }");
    const auto rr = build(regularised);
    EXPECT_NO_THROW(treatmentFor(regularised, *rr));
    // Stress relaxation bounds the stress itself.
    const std::string relaxed = muIText("stressTreatment stressRelaxation; stressRelaxationCoeffs { }");
    EXPECT_NO_THROW(treatmentFor(relaxed, *r));
    const std::string plastic = muIText("stressTreatment elastoPlastic; elastoPlasticCoeffs { }");
    EXPECT_NO_THROW(treatmentFor(plastic, *r));
    // Unknown treatment lists the valid ones; a missing coefficient block is named.
    expectError([&] { treatmentFor(muIText("stressTreatment capIt; capItCoeffs { }"), *r); },
                {"capIt", "viscosityCap", "stressRelaxation", "elastoPlastic"});
    expectError([&] { treatmentFor(muIText("stressTreatment viscosityCap;"), *r); },
                {"viscosityCapCoeffs"});
}

// dt_visc = C_v h^2 rho / eta_capped with C_v = 0.125 (default), set by the
// particle with the largest capped kinematic viscosity.
TEST(StressTreatment, ViscosityCapTimeStep)
{
    const std::string text = regularisedText("grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 20; }");
    const auto r = build(text);
    const auto t = treatmentFor(text, *r);
    const size_t n = 6;
    ParticleSet particles;
    particles.resize(n);
    const scalar rho = 1550;
    std::vector<Tensor> L(n, Tensor::Zero());
    std::vector<scalar> gd(n, 0.0), p(n, 2000.0), eta(n);
    for (size_t i = 0; i < n; ++i)
    {
        particles.density[i] = rho;
        eta[i] = r->viscosity(gd[i], p[i], rho);   // mu_s p / alpha_r = 7.6e8 >> etaMax
        ASSERT_GT(eta[i], 20);
    }
    const StressInputs in{L, gd, p, eta, n};
    const scalar h = 1.3e-3;
    EXPECT_NEAR(t->viscousTimeStep(particles, in, h), 0.125*h*h*rho/20, 1e-15);

    // A lighter particle under the cap sets nu = eta/rho: the largest nu wins.
    particles.density[3] = 1000;
    EXPECT_NEAR(t->viscousTimeStep(particles, in, h), 0.125*h*h*1000/20, 1e-15);
    // Below the cap the rheology's own eta counts.
    for (size_t i = 0; i < n; ++i) eta[i] = 2.0;
    particles.density[3] = rho;
    EXPECT_NEAR(t->viscousTimeStep(particles, in, h), 0.125*h*h*rho/2.0, 1e-15);
    // No viscosity at all: no limit.
    for (size_t i = 0; i < n; ++i) eta[i] = 0;
    EXPECT_TRUE(std::isinf(t->viscousTimeStep(particles, in, h)));

    // An explicit viscousNumber replaces 0.125.
    const std::string other = regularisedText("grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 20; viscousNumber 0.25; }");
    const auto t2 = treatmentFor(other, *r);
    for (size_t i = 0; i < n; ++i) eta[i] = 1e9;
    EXPECT_NEAR(t2->viscousTimeStep(particles, in, h), 0.25*h*h*rho/20, 1e-15);
}

// The capped stress is min(eta, etaMax) times the deviatoric strain rate.
TEST(StressTreatment, ViscosityCapStress)
{
    const std::string text = regularisedText("grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 20; }");
    const auto r = build(text);
    const auto t = treatmentFor(text, *r);
    ParticleSet particles;
    particles.resize(2);
    std::vector<Tensor> L(2, Tensor::Zero());
    L[0](0, 1) = 3;
    L[1](0, 0) = 1;
    std::vector<scalar> gd(2), p(2, 100.0), eta{1e6, 4.0};
    for (size_t i = 0; i < 2; ++i)
    {
        gd[i] = StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(L[i]));
    }
    std::vector<Tensor> tau(2);
    t->stress(particles, StressInputs{L, gd, p, eta, 2}, tau);
    EXPECT_LT((tau[0] - 20*StressTreatment::deviatoricStrainRate(L[0])).norm(), 1e-12);
    EXPECT_LT((tau[1] - 4*StressTreatment::deviatoricStrainRate(L[1])).norm(), 1e-12);
    // Simple shear u = (3 y, 0): gammaDot = L + L^T has off-diagonal 3, |.| = sqrt(1/2 * 2 * 9) = 3.
    EXPECT_DOUBLE_EQ(gd[0], 3);
    // Deviatoric: trace free.
    EXPECT_NEAR(StressTreatment::deviatoricStrainRate(L[1]).trace(), 0, 1e-15);
}

// The compact operator carries all of a Newtonian fluid's viscosity (constant
// eta, where it is exact), but of a frictional rheology's capped viscosity only
// up to compactViscosityFraction rho0 c0 h (0.02 by default), as the carried
// stresses do; the fraction is range-checked.
TEST(StressTreatment, ViscosityCapCompactPartBoundedForFrictionalRheologies)
{
    const scalar rhoC0h = 1550*30*1.3e-3;
    const std::string newtonian = rheologyText("newtonian", "nu 1e-2;");
    const auto rn = build(newtonian);
    const auto tn = treatmentFor(newtonian, *rn);
    EXPECT_DOUBLE_EQ(tn->compactViscosity(15.5, rhoC0h), 15.5);

    const std::string capped = regularisedText("grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 50; }");
    const auto r = build(capped);
    const auto t = treatmentFor(capped, *r);
    EXPECT_DOUBLE_EQ(t->compactViscosity(0.1, rhoC0h), 0.1);
    EXPECT_DOUBLE_EQ(t->compactViscosity(2.0, rhoC0h), 0.02*rhoC0h);
    EXPECT_DOUBLE_EQ(t->compactViscosity(1e9, rhoC0h), 0.02*rhoC0h);

    const std::string wider = regularisedText
    (
        "grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 50; compactViscosityFraction 0.1; }"
    );
    EXPECT_DOUBLE_EQ(treatmentFor(wider, *r)->compactViscosity(1e9, rhoC0h), 0.1*rhoC0h);
    // A fraction as large as 1 would make the compact part the whole cap again.
    const std::string tooWide = regularisedText
    (
        "grain", "stressTreatment viscosityCap; viscosityCapCoeffs { etaMax 50; compactViscosityFraction 1; }"
    );
    expectError([&] { treatmentFor(tooWide, *r); }, {"compactViscosityFraction"});
}

//- Random velocity gradient with entries of size up to scale.
Tensor randomGradient(std::mt19937& random, scalar scale)
{
    std::uniform_real_distribution<scalar> u(-scale, scale);
    Tensor L;
    for (int a = 0; a < dim; ++a)
    {
        for (int b = 0; b < dim; ++b) L(a, b) = u(random);
    }
    return L;
}

// Stress relaxation keeps |tau| <= mu(I) p after advance(), for random velocity
// gradients, pressures (zero included) and start-of-step stresses (some far
// beyond the limit), for both frictional laws.
TEST(StressTreatment, StressRelaxationRespectsThePlasticLimit)
{
    for (const std::string& base : {regularisedText(), muIText()})
    {
        const std::string text = base + " stressTreatment stressRelaxation; stressRelaxationCoeffs { shearModulusFraction 0.5; }";
        const auto r = build(text);
        const auto t = treatmentFor(text, *r);
        EXPECT_EQ(t->name(), "stressRelaxation");
        EXPECT_TRUE(t->boundsViscosity());
        const size_t n = 400;
        ParticleSet particles;
        particles.resize(n);
        for (size_t i = 0; i < n; ++i) particles.density[i] = 1550;
        t->initialise(particles);
        const auto names = gsph::StressRelaxation::componentNames();
        ASSERT_EQ(particles.extra.size(), names.size());
        ASSERT_EQ(names.size(), size_t(dim*(dim + 1)/2));

        std::mt19937 random(17);
        std::uniform_real_distribution<scalar> logP(0, 4);
        std::uniform_real_distribution<scalar> u(-1, 1);
        std::vector<Tensor> L(n);
        std::vector<scalar> gd(n), p(n), eta(n);
        auto extraAtStart = particles.extra;
        for (size_t i = 0; i < n; ++i)
        {
            L[i] = randomGradient(random, i % 3 == 0 ? 1e-6 : 50.0);
            gd[i] = StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(L[i]));
            p[i] = i % 10 == 0 ? 0.0 : std::pow(10.0, logP(random));
            eta[i] = r->viscosity(gd[i], p[i], 1550);
            for (auto& component : extraAtStart) component[i] = 1e5*u(random);
        }
        const StressInputs in{L, gd, p, eta, n};
        for (const scalar dt : {1e-7, 1e-5, 1e-3})
        {
            t->advance(particles, extraAtStart, in, *r, dt);
            std::vector<Tensor> tau(n);
            t->stress(particles, in, tau);
            for (size_t i = 0; i < n; ++i)
            {
                const scalar limit = r->friction(gd[i], p[i])*p[i];
                const scalar size = StressTreatment::magnitude(tau[i]);
                EXPECT_FALSE(std::isnan(size)) << i;
                EXPECT_LE(size, limit*(1 + 1e-12) + 1e-300) << "particle " << i << ", p = " << p[i];
                EXPECT_LT((tau[i] - tau[i].transpose()).norm(), 1e-9*(1 + size)) << "not symmetric";
            }
        }
        // advance() integrates from the start-of-step state, the current
        // stress entering only through the Jaumann rotation: without spin,
        // repeating it gives the same stress, it does not accumulate.
        std::vector<Tensor> symmetric(n);
        for (size_t i = 0; i < n; ++i) symmetric[i] = (0.5*(L[i] + L[i].transpose())).eval();
        const StressInputs noSpin{symmetric, gd, p, eta, n};
        t->advance(particles, extraAtStart, noSpin, *r, 1e-5);
        const auto once = particles.extra;
        t->advance(particles, extraAtStart, noSpin, *r, 1e-5);
        EXPECT_EQ(particles.extra, once);
    }
}

//- A treatment of the regularised law built from its name and coefficient text.
struct CarriedStress
{
    //- Build rheology and treatment from rheologyProperties text.
    explicit CarriedStress(const std::string& treatmentText)
    :
        rheology(build(regularisedText("grain", treatmentText))),
        treatment(treatmentFor(regularisedText("grain", treatmentText), *rheology))
    {
        particles.resize(1);
        particles.density[0] = 1550;
        treatment->initialise(particles);
    }

    //- One step of dt under velocity gradient L at pressure p, from the current stress.
    Tensor step(const Tensor& L, scalar p, scalar dt)
    {
        std::vector<Tensor> Ls{L}, tau(1);
        std::vector<scalar> gd{StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(L))};
        std::vector<scalar> ps{p}, eta{rheology->viscosity(gd[0], p, 1550)};
        const StressInputs in{Ls, gd, ps, eta, 1};
        const auto start = particles.extra;
        treatment->advance(particles, start, in, *rheology, dt);
        treatment->stress(particles, in, tau);
        return tau[0];
    }

    //- The regularised mu(I) law.
    std::unique_ptr<Rheology> rheology;
    //- The treatment under test.
    std::unique_ptr<StressTreatment> treatment;
    //- One particle carrying the stress.
    ParticleSet particles;
};

// The creep of a deposit at rest (the README's deposit row): below yield, a
// static zone's strain rate is the particles' vibration, zero on average. The
// elastic-plastic stress is then exactly the elastic sum tau_0 + G sum
// gammaDot'_k dt (symmetric gradients: no spin), which oscillates about
// tau_0 and is tau_0 again after whole periods, while the Maxwell stress of
// stressRelaxation relaxes at the rate G |gammaDot|/(mu p) that the vibration
// sets and loses most of it: the shear that held the deposit.
TEST(StressTreatment, ElastoPlasticHoldsStressBelowYieldUnderVibration)
{
    const scalar p = 300;          // about 2 cm deep in the deposit
    const scalar amplitude = 0.05; // 1/s, the strain-rate noise of a 4 mm deposit at rest
    const scalar dt = 2.5e-5;      // the tutorial's acoustic step
    const int perPeriod = 100;     // a 400 Hz vibration
    const int steps = 200*perPeriod;
    CarriedStress plastic("stressTreatment elastoPlastic; elastoPlasticCoeffs { shearModulusFraction 0.5; }");
    CarriedStress maxwell("stressTreatment stressRelaxation; stressRelaxationCoeffs { shearModulusFraction 0.5; }");
    EXPECT_EQ(plastic.treatment->name(), "elastoPlastic");
    const scalar G = dynamic_cast<const gsph::StressRelaxation&>(*plastic.treatment).G();
    const scalar limit = plastic.rheology->friction(0, p)*p;

    // Load both to half the yield stress in simple shear (one elastic step).
    Tensor shear = Tensor::Zero();
    shear(0, 1) = shear(1, 0) = 0.25*limit/(G*1e-3);
    const Tensor loaded = plastic.step(shear, p, 1e-3);
    EXPECT_LT(std::abs(StressTreatment::magnitude(loaded) - 0.5*limit), 1e-9*limit);
    maxwell.step(shear, p, 1e-3);

    std::mt19937 random(5);
    Tensor pattern = randomGradient(random, 1);
    pattern = (0.5*(pattern + pattern.transpose())).eval();
    pattern *= amplitude/StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(pattern));
    Tensor elastic = loaded, tauPlastic, tauMaxwell;
    scalar largest = 0;
    for (int k = 0; k < steps; ++k)
    {
        const Tensor L = std::cos(2*M_PI*(k + 0.5)/perPeriod)*pattern;
        elastic += G*dt*StressTreatment::deviatoricStrainRate(L);
        tauPlastic = plastic.step(L, p, dt);
        tauMaxwell = maxwell.step(L, p, dt);
        largest = std::max(largest, StressTreatment::magnitude(elastic));
    }
    ASSERT_LT(largest, limit) << "the vibration alone must stay below yield";
    EXPECT_LT((tauPlastic - elastic).norm(), 1e-9*limit);
    EXPECT_LT((tauPlastic - loaded).norm(), 1e-6*limit);
    EXPECT_LT(StressTreatment::magnitude(tauMaxwell), 0.1*StressTreatment::magnitude(loaded));
}

// Under a rigid rotation (L antisymmetric: no strain rate) the Jaumann rate
// only turns the stress, tau(t) = R tau_0 R^T with R the rotation by omega t.
// Leaping as Verlet does, tau^{n+1} from tau^{n-1} over 2 dt with the
// rotation of the current stress tau^n, follows it to second order and keeps
// its size; a rotation taken at tau^{n-1} (forward Euler over 2 dt) would
// grow it by (1 + (2 omega dt)^2)^(steps/2), 22 % here.
TEST(StressTreatment, CarriedStressRotatesWithTheCurrentStress)
{
    CarriedStress plastic("stressTreatment elastoPlastic; elastoPlasticCoeffs { shearModulusFraction 0.5; }");
    const scalar omega = 10, dt = 1e-3, p = 1e4;
    const int steps = 1000;
    Tensor L = Tensor::Zero();
    L(0, 1) = -omega;
    L(1, 0) = omega;   // u = omega (-y, x): rotation at rate omega
    std::vector<Tensor> Ls{L}, tau(1);
    std::vector<scalar> gd{0}, ps{p}, eta{plastic.rheology->viscosity(0, p, 1550)};
    const StressInputs in{Ls, gd, ps, eta, 1};
    Tensor tau0 = Tensor::Zero();
    tau0(0, 0) = 100;
    tau0(1, 1) = -100;
    auto set = [&](const Tensor& t)   // the stored components xx, xy, (xz,) yy, (yz, zz)
    {
        int k = 0;
        for (int a = 0; a < dim; ++a)
        {
            for (int b = a; b < dim; ++b) plastic.particles.extra[k++][0] = t(a, b);
        }
    };
    auto rotated = [&](scalar time)   // about the last axis in 3D
    {
        const scalar c = std::cos(omega*time), sn = std::sin(omega*time);
        Tensor R = Tensor::Identity();
        R(0, 0) = c;
        R(0, 1) = -sn;
        R(1, 0) = sn;
        R(1, 1) = c;
        return Tensor(R*tau0*R.transpose());
    };
    // Level n-1 exact at -dt, level n the start: then leap.
    set(rotated(-dt));
    auto previous = plastic.particles.extra;
    set(tau0);
    for (int k = 0; k < steps; ++k)
    {
        const auto current = plastic.particles.extra;
        plastic.treatment->advance(plastic.particles, previous, in, *plastic.rheology, 2*dt);
        previous = current;
    }
    plastic.treatment->stress(plastic.particles, in, tau);
    const Tensor exact = rotated(steps*dt);
    EXPECT_NEAR(StressTreatment::magnitude(tau[0]), 100, 0.5);
    EXPECT_LT((tau[0] - exact).norm(), 0.02*exact.norm());
}

// Beyond yield the trial stress is returned radially: the size is mu(I) p and
// the direction is the trial's; the stress is exactly the elastic increment
// below yield (one step from zero).
TEST(StressTreatment, ElastoPlasticReturnsToTheYieldSurface)
{
    CarriedStress plastic("stressTreatment elastoPlastic; elastoPlasticCoeffs { shearModulusFraction 0.5; }");
    const scalar G = dynamic_cast<const gsph::StressRelaxation&>(*plastic.treatment).G();
    const scalar p = 500;
    Tensor L = Tensor::Zero();
    L(0, 0) = 3;
    L(1, 1) = -3;
    L(0, 1) = L(1, 0) = 2;   // symmetric: no spin
    const Tensor direction = StressTreatment::deviatoricStrainRate(L);
    const scalar gd = StressTreatment::magnitude(direction);

    const scalar small = 1e-3*plastic.rheology->friction(gd, p)*p/(G*gd);
    const Tensor below = plastic.step(L, p, small);
    EXPECT_LT((below - G*small*direction).norm(), 1e-9*below.norm());

    plastic.particles.extra.assign(plastic.particles.extra.size(), std::vector<scalar>(1, 0.0));
    const Tensor beyond = plastic.step(L, p, 1e-3);   // trial G gd dt = 1e5 Pa >> mu p
    const scalar limit = plastic.rheology->friction(gd, p)*p;
    EXPECT_NEAR(StressTreatment::magnitude(beyond), limit, 1e-9*limit);
    EXPECT_LT((beyond/limit - direction/gd).norm(), 1e-9);
}

// elastoPlastic takes its yield stress from a frictional rheology: with a
// Newtonian fluid it is a clear error naming both.
TEST(StressTreatment, ElastoPlasticNeedsAFrictionalRheology)
{
    const std::string newtonian = rheologyText("newtonian", "nu 1e-3;",
                                               "stressTreatment elastoPlastic; elastoPlasticCoeffs { }");
    const auto r = build(newtonian);
    expectError([&] { treatmentFor(newtonian, *r); }, {"elastoPlastic", "newtonian", "stressRelaxation"});
}

// Far from the plastic limit and over many Maxwell times eta/G, the relaxed
// stress is the viscous stress eta gammaDot' (the exact integral of
// dtau/dt = G gammaDot' - tau G/eta with no spin); over a tiny step it is the
// elastic increment G gammaDot' dt.
TEST(StressTreatment, StressRelaxationTendsToViscousStress)
{
    const std::string text = regularisedText() + " stressTreatment stressRelaxation; stressRelaxationCoeffs { shearModulusFraction 0.5; }";
    const auto r = build(text);
    const auto t = treatmentFor(text, *r);
    const scalar G = dynamic_cast<const gsph::StressRelaxation&>(*t).G();
    EXPECT_DOUBLE_EQ(G, 0.5*1550*30*30);
    ParticleSet particles;
    particles.resize(1);
    particles.density[0] = 1550;
    t->initialise(particles);
    Tensor L = Tensor::Zero();
    L(0, 0) = 2;
    L(1, 1) = -2;   // pure extension, symmetric: no spin
    std::vector<Tensor> Ls{L};
    std::vector<scalar> gd{StressTreatment::magnitude(StressTreatment::deviatoricStrainRate(L))};
    std::vector<scalar> p{1e4};
    const scalar eta = 1.0;   // far below mu p / gd ~ 800: the limit does not bind
    std::vector<scalar> etas{eta};
    const StressInputs in{Ls, gd, p, etas, 1};
    const auto start = particles.extra;
    std::vector<Tensor> tau(1);

    t->advance(particles, start, in, *r, 100*eta/G);
    t->stress(particles, in, tau);
    const Tensor viscous = eta*StressTreatment::deviatoricStrainRate(L);
    EXPECT_LT((tau[0] - viscous).norm(), 1e-9*viscous.norm());

    const scalar dt = 1e-6*eta/G;
    t->advance(particles, start, in, *r, dt);
    t->stress(particles, in, tau);
    const Tensor elastic = G*dt*StressTreatment::deviatoricStrainRate(L);
    EXPECT_LT((tau[0] - elastic).norm(), 1e-5*elastic.norm());
}

} // namespace

} // namespace rheologyTest
