// Drag laws vs values worked by hand from each PUBLISHED formula (not from the β rewriting
// in core/src/drag_*.cpp). The literals were computed with python3 from:
//   SchillerNaumann  F = (π d²/8) C_d ρ w²,  C_d = 24/Re (1 + 0.15 Re^0.687) | 0.44 (Re >= 1000)
//   PCDD             F = (π d²/8) C_d ρ w² ε²,
//                    C_d = 24 μ ε^−3.7/(ρ w d) + 3.6 μ^0.313 ε^−4.387/(ρ w d)^0.313   (doc/design.md §1.2)
//   WenYu            K = 0.75 C_d(Re_s) ε φ ρ w ε^−2.65 / d,  Re_s = ε Re,  β = K V_p/φ
//   Ergun            K = 150 φ² μ/(ε d²) + 1.75 φ ρ w / d,  β = K V_p/φ
//   Gidaspow         Ergun for ε < 0.8, WenYu otherwise
//   DiFelice         F = (π d²/8) C_d ρ ε² w² ε^−χ,  C_d = (0.63 + 4.8/√Re_s)²,
//                    χ = 3.7 − 0.65 exp(−(1.5 − log10 Re_s)²/2)
//   KochHill         MFiX DRAG_TYPE KOCH_HILL: K = 18 μ ε² φ F/d² with F(φ, Re = ε Re/2) of
//                    Benyahia et al. (2006), branch by branch; β = K V_p/φ
//   Beetstra         F_d = 3π μ d ε w F, F = 10φ/ε² + ε²(1 + 1.5√φ)
//                    + 0.413 Re_s/(24 ε²) (1/ε + 3εφ + 8.4 Re_s^−0.343)/(1 + 10^(3φ) Re_s^−(1+4φ)/2)
// with ρ = 1.28 kg/m³, μ = 1.7e-5 Pa s, V_p = π d³/6, Re = ρ w d/μ; the points cover
// Re ≈ 0.4, 4, 12 and 1506 and each law's branches (KochHill: φ <= 0.01 both sides of
// Re_1, φ > 0.01 both sides of Re_2, φ >= 0.4).
// The laws are those of the registry (pcdd::drag_law_names); every one must have rows in
// kHandValues and kStokesLimits below, or EveryLawHasReferenceValues fails naming it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>

#include "pcdd/drag/DiFelice.hpp"
#include "pcdd/drag/Gidaspow.hpp"
#include "pcdd/drag_law.hpp"
#include "pcdd/errors.hpp"

namespace {

constexpr double kRho = 1.28, kMu = 1.7e-5, kD = 54e-6;

pcdd::DragInput input(double eps, double slip, double d = kD) {
  return pcdd::DragInput{eps, slip, d, kRho, kMu};
}

double beta(const std::string& law, const pcdd::DragInput& in) {
  return pcdd::make_drag_law(law)->beta(in);
}

struct HandValue {
  const char* law;
  double eps, slip, d, beta;
};

const HandValue kHandValues[] = {
    {"SchillerNaumann", 1.0, 0.1, 5.4e-05, 9.351295912934715e-09},
    {"SchillerNaumann", 0.6, 1.0, 5.4e-05, 1.205363372040028e-08},
    {"SchillerNaumann", 1.0, 20.0, 0.001, 4.423362456254429e-06},
    {"PCDD", 0.45, 0.1, 5.4e-05, 3.832834023722497e-08},
    {"PCDD", 0.7, 1.0, 5.4e-05, 2.3835020921924756e-08},
    {"PCDD", 0.95, 3.0, 5.4e-05, 1.7618317474229403e-08},
    {"WenYu", 0.45, 0.1, 5.4e-05, 7.514910214139347e-08},
    {"WenYu", 0.85, 1.0, 5.4e-05, 1.7989243781970528e-08},
    {"WenYu", 0.9, 20.0, 0.001, 5.2632304615476976e-06},
    {"Ergun", 0.45, 0.1, 5.4e-05, 8.84636802758341e-08},
    {"Ergun", 0.6, 1.0, 5.4e-05, 5.148643102632784e-08},
    {"Ergun", 0.79, 3.0, 5.4e-05, 2.9425893815890465e-08},
    {"Gidaspow", 0.45, 0.1, 5.4e-05, 8.84636802758341e-08},
    {"Gidaspow", 0.79, 3.0, 5.4e-05, 2.9425893815890465e-08},
    {"Gidaspow", 0.85, 1.0, 5.4e-05, 1.7989243781970528e-08},
    {"DiFelice", 0.45, 0.1, 5.4e-05, 7.668617469949466e-08},
    {"DiFelice", 0.7, 1.0, 5.4e-05, 2.8384164795951428e-08},
    {"DiFelice", 0.95, 20.0, 0.001, 6.231264209290907e-06},
    {"KochHill", 0.995, 0.1, 5.4e-05, 9.215382297181617e-09},
    {"KochHill", 0.995, 20.0, 0.001, 5.100515339721243e-06},
    {"KochHill", 0.7, 0.1, 5.4e-05, 4.176957336877847e-08},
    {"KochHill", 0.7, 20.0, 0.001, 1.1968963852561617e-05},
    {"KochHill", 0.5, 1.0, 5.4e-05, 8.714175480345978e-08},
    {"KochHill", 0.95, 3.0, 5.4e-05, 1.9670382765128414e-08},
    {"Beetstra", 0.45, 0.1, 5.4e-05, 1.0741307557094313e-07},
    {"Beetstra", 0.7, 1.0, 5.4e-05, 4.3851083502405764e-08},
    {"Beetstra", 0.95, 20.0, 0.001, 7.975949913665397e-06},
};

TEST(DragLaws, MatchHandWorkedPublishedValues) {
  for (const HandValue& v : kHandValues) {
    const double b = beta(v.law, input(v.eps, v.slip, v.d));
    // Same formula, different algebra: agreement to rounding.
    EXPECT_NEAR(b, v.beta, 1e-12 * v.beta) << v.law << " at eps=" << v.eps << " slip=" << v.slip;
  }
}

// The registry is the one list: sorted, no name twice, each name selecting the law of that
// name, and every header in core/include/pcdd/drag/ (one per law) registered — a law whose .cpp
// lacks its PCDD_REGISTER_DRAG_LAW line fails here.
TEST(DragLaws, RegistryHoldsEveryLawHeaderOnceAndInOrder) {
  const std::vector<std::string> names = pcdd::drag_law_names();
  ASSERT_FALSE(names.empty());
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_EQ(std::set<std::string>(names.begin(), names.end()).size(), names.size());
  for (const std::string& n : names) EXPECT_EQ(pcdd::make_drag_law(n)->name(), n);
  const auto dir = std::filesystem::path(__FILE__).parent_path() / ".." / ".." / "core" /
                   "include" / "pcdd" / "drag";
  ASSERT_TRUE(std::filesystem::is_directory(dir)) << dir;
  std::vector<std::string> headers;
  for (const auto& f : std::filesystem::directory_iterator(dir))
    if (f.path().extension() == ".hpp") headers.push_back(f.path().stem().string());
  std::sort(headers.begin(), headers.end());
  EXPECT_EQ(headers, names) << "a header of " << dir << " without a registered law, or back";
}

TEST(DragLaws, UnknownNameListsKnownNames) {
  try {
    pcdd::make_drag_law("NoSuchLaw");
    FAIL() << "no exception";
  } catch (const pcdd::InvalidArgument& e) {
    const std::string msg = e.what();
    EXPECT_EQ(e.argument(), "drag law");
    EXPECT_NE(msg.find("NoSuchLaw"), std::string::npos);
    for (const std::string& n : pcdd::drag_law_names()) EXPECT_NE(msg.find(n), std::string::npos) << n;
  }
}

// PCDD's voidage functions are 1 at ε = 1, where it must be the single-sphere law.
TEST(DragLaws, PcddEqualsSchillerNaumannAtPorosityOne) {
  for (double slip : {0.0, 1e-6, 0.01, 0.5, 1.7, 10.0, 60.0}) {
    const auto in = input(1.0, slip);
    EXPECT_NEAR(beta("PCDD", in), beta("SchillerNaumann", in), 1e-14 * beta("SchillerNaumann", in)) << slip;
  }
}

TEST(DragLaws, GidaspowSwitchesExactlyAtPointEight) {
  const double below = std::nextafter(pcdd::drag::Gidaspow::published_switch_porosity, 0.0);
  for (double slip : {0.0, 0.3, 3.0}) {
    EXPECT_EQ(beta("Gidaspow", input(below, slip)), beta("Ergun", input(below, slip)));
    EXPECT_EQ(beta("Gidaspow", input(0.8, slip)), beta("WenYu", input(0.8, slip)));
  }
}

// Coefficients (<Law>Coeffs on the gas side). Moving Gidaspow's switch porosity hands a point
// to the law on the other side of it: the hand-worked Wen–Yu value at ε = 0.45 (Ergun's by
// default), and Ergun's exchange coefficient written out here at ε = 0.85 (Wen–Yu's by default).
TEST(DragLaws, GidaspowSwitchPorosityMovesTheSwitch) {
  const auto at_04 = pcdd::make_drag_law("Gidaspow", {{"switchPorosity", 0.4}});
  EXPECT_NEAR(at_04->beta(input(0.45, 0.1)), 7.514910214139347e-08, 1e-12 * 7.5e-08);  // WenYu
  EXPECT_NEAR(beta("Gidaspow", input(0.45, 0.1)), 8.84636802758341e-08, 1e-12 * 8.8e-08);  // Ergun

  const double eps = 0.85, w = 1.0, phi = 1.0 - eps, vp = M_PI * kD * kD * kD / 6.0;
  const double k_ergun = 150.0 * phi * phi * kMu / (eps * kD * kD) + 1.75 * phi * kRho * w / kD;
  const auto at_09 = pcdd::make_drag_law("Gidaspow", {{"switchPorosity", 0.9}});
  EXPECT_NEAR(at_09->beta(input(eps, w)), k_ergun * vp / phi, 1e-12 * k_ergun * vp / phi);
  EXPECT_NEAR(beta("Gidaspow", input(eps, w)), 1.7989243781970528e-08, 1e-12 * 1.8e-08);  // WenYu

  // The moved switch is as sharp as the published one: ε_s itself goes to Wen–Yu.
  const auto at_06 = pcdd::make_drag_law("Gidaspow", {{"switchPorosity", 0.6}});
  const double below = std::nextafter(0.6, 0.0);
  EXPECT_EQ(at_06->beta(input(below, 0.3)), beta("Ergun", input(below, 0.3)));
  EXPECT_EQ(at_06->beta(input(0.6, 0.3)), beta("WenYu", input(0.6, 0.3)));
}

// Ergun's constants changed to Macdonald et al.'s (1979) 180 and 1.8: the model-A fixed-bed
// balance gives their modified Ergun pressure drop.
TEST(DragLaws, ErgunConstantsGiveTheModifiedPressureDrop) {
  const double eps = 0.45, u_sup = 0.01, phi = 1.0 - eps, vp = M_PI * kD * kD * kD / 6.0;
  const auto law =
      pcdd::make_drag_law("Ergun", {{"viscousConstant", 180.0}, {"inertialConstant", 1.8}});
  const double dpdz = phi / vp * law->beta(input(eps, u_sup / eps)) * (u_sup / eps) / eps;
  const double macdonald = 180.0 * kMu * phi * phi * u_sup / (eps * eps * eps * kD * kD) +
                           1.8 * kRho * phi * u_sup * u_sup / (eps * eps * eps * kD);
  EXPECT_NEAR(dpdz, macdonald, 1e-12 * macdonald);
}

// A law holds every coefficient it declares: the published value unless one was given.
TEST(DragLaws, CoefficientsInUseArePublishedUnlessGiven) {
  EXPECT_EQ(pcdd::make_drag_law("Gidaspow")->coefficients(),
            (pcdd::DragCoefficients{{"switchPorosity", 0.8}}));
  EXPECT_EQ(pcdd::make_drag_law("Ergun")->coefficients(),
            (pcdd::DragCoefficients{{"inertialConstant", 1.75}, {"viscousConstant", 150.0}}));
  EXPECT_EQ(pcdd::make_drag_law("Ergun", {{"inertialConstant", 1.8}})->coefficients(),
            (pcdd::DragCoefficients{{"inertialConstant", 1.8}, {"viscousConstant", 150.0}}));
  EXPECT_TRUE(pcdd::make_drag_law("PCDD")->coefficients().empty());
  for (const std::string& n : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(n);
    const auto& declared = pcdd::drag_law_coefficients(n);
    EXPECT_EQ(law->coefficients().size(), declared.size()) << n;
    for (const pcdd::DragCoefficient& c : declared) {
      EXPECT_EQ(law->coefficients().at(c.name), c.published) << n << " " << c.name;
      EXPECT_TRUE(c.published > c.lower && c.published <= c.upper) << n << " " << c.name;
    }
  }
}

TEST(DragLaws, UnknownCoefficientNamesLawKeyAndKnownOnes) {
  try {
    pcdd::make_drag_law("Gidaspow", {{"switchPorosit", 0.7}});
    FAIL() << "no exception";
  } catch (const pcdd::InvalidArgument& e) {
    const std::string msg = e.what();
    for (const char* part : {"Gidaspow", "'switchPorosit'", "known: switchPorosity"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " not in: " << msg;
  }
  try {
    pcdd::make_drag_law("PCDD", {{"exponent", 3.7}});
    FAIL() << "no exception";
  } catch (const pcdd::InvalidArgument& e) {
    const std::string msg = e.what();
    for (const char* part : {"PCDD", "'exponent'", "no coefficients"})
      EXPECT_NE(msg.find(part), std::string::npos) << part << " not in: " << msg;
  }
}

TEST(DragLaws, CoefficientOutOfRangeNamesItAndTheValue) {
  struct Bad {
    const char* law;
    const char* key;
    double value;
    const char* shown;
  };
  const Bad bad[] = {
      {"Gidaspow", "switchPorosity", 1.5, "1.5"},  {"Gidaspow", "switchPorosity", 0.0, "got 0"},
      {"Gidaspow", "switchPorosity", NAN, "nan"},  {"Ergun", "viscousConstant", -150.0, "-150"},
      {"Ergun", "inertialConstant", INFINITY, "inf"},
  };
  for (const Bad& b : bad) {
    try {
      pcdd::make_drag_law(b.law, {{b.key, b.value}});
      ADD_FAILURE() << b.law << " " << b.key << " " << b.value << " accepted";
    } catch (const pcdd::InvalidArgument& e) {
      const std::string msg = e.what();
      for (const char* part : {b.law, b.key, b.shown})
        EXPECT_NE(msg.find(part), std::string::npos) << part << " not in: " << msg;
    }
  }
}

// β at zero slip: each law's analytic Stokes limit (written in its header).
struct Limit {
  const char* law;
  double eps, beta0;
};
const double kStokes = 3.0 * M_PI * kMu * kD;
const double kKochHillF0At03 = 9.850021254185842;  // F0(φ = 0.3), MFiX formula, python3
const Limit kStokesLimits[] = {
    {"SchillerNaumann", 0.5, kStokes},
    {"PCDD", 0.5, kStokes * std::pow(0.5, -1.7)},
    {"WenYu", 0.5, kStokes * std::pow(0.5, -2.65)},
    {"Ergun", 0.5, 25.0 * M_PI * kMu * kD * 0.5 / 0.5},
    {"Gidaspow", 0.9, kStokes * std::pow(0.9, -2.65)},
    {"DiFelice", 0.5, 2.88 * M_PI * kMu * kD * std::pow(0.5, -2.7)},
    {"KochHill", 1.0, kStokes},                                       // φ <= 0.01: F = 1
    {"KochHill", 0.7, kStokes * 0.49 * kKochHillF0At03},              // 3πμd ε² F0
    {"KochHill", 0.5, 30.0 * M_PI * kMu * kD * 0.5 / 0.5},            // F0 = 10φ/ε³ (CK)
    {"Beetstra", 1.0, kStokes},
    {"Beetstra", 0.6, kStokes * 0.6 * (10.0 * 0.4 / 0.36 + 0.36 * (1.0 + 1.5 * std::sqrt(0.4)))},
};

// ... and the law approaches it continuously (no 0·∞ in the closed forms).
TEST(DragLaws, FiniteStokesLimitEqualsAnalyticValue) {
  for (const Limit& l : kStokesLimits) {
    const double b0 = beta(l.law, input(l.eps, 0.0));
    EXPECT_TRUE(std::isfinite(b0)) << l.law;
    EXPECT_NEAR(b0, l.beta0, 1e-12 * l.beta0) << l.law << " eps=" << l.eps;
    // 1e-9 m/s is Re ~ 4e-9: the inertial corrections (smallest power Re^0.5) are < 1e-4.
    EXPECT_NEAR(beta(l.law, input(l.eps, 1e-9)), l.beta0, 1e-3 * l.beta0) << l.law;
  }
}

// A law of the registry without hand-worked values or a Stokes limit here is a failure, not a
// law that goes untested.
TEST(DragLaws, EveryLawHasReferenceValues) {
  for (const std::string& n : pcdd::drag_law_names()) {
    const auto hand = std::count_if(std::begin(kHandValues), std::end(kHandValues),
                                    [&](const HandValue& v) { return n == v.law; });
    const auto limit = std::count_if(std::begin(kStokesLimits), std::end(kStokesLimits),
                                     [&](const Limit& l) { return n == l.law; });
    EXPECT_GE(hand, 1) << "drag law " << n << " has no row in kHandValues (tests/core/test_drag_laws.cpp)";
    EXPECT_GE(limit, 1) << "drag law " << n << " has no row in kStokesLimits (tests/core/test_drag_laws.cpp)";
  }
  for (const HandValue& v : kHandValues) EXPECT_NO_THROW(pcdd::make_drag_law(v.law)) << v.law;
  for (const Limit& l : kStokesLimits) EXPECT_NO_THROW(pcdd::make_drag_law(l.law)) << l.law;
}

// Ergun's β in the model-A fixed-bed balance, −∇p = n β |w| / ε with n = φ/V_p and
// |w| = U/ε, must reproduce Ergun's pressure drop (an independent way of writing the same law).
TEST(DragLaws, ErgunBetaReproducesErgunPressureDrop) {
  const double eps = 0.45, u_sup = 0.01;
  const double phi = 1.0 - eps, vp = M_PI * kD * kD * kD / 6.0;
  const double b = beta("Ergun", input(eps, u_sup / eps));
  const double dpdz = phi / vp * b * (u_sup / eps) / eps;
  const double ergun = 150.0 * kMu * phi * phi * u_sup / (eps * eps * eps * kD * kD) +
                       1.75 * kRho * phi * u_sup * u_sup / (eps * eps * eps * kD);
  EXPECT_NEAR(dpdz, ergun, 1e-12 * ergun);
}

TEST(DragLaws, DiFeliceExponentLimits) {
  EXPECT_EQ(pcdd::drag::DiFelice::chi(0.0), 3.7);
  // Minimum of χ at log10 Re = 1.5 is 3.7 − 0.65 = 3.05.
  EXPECT_NEAR(pcdd::drag::DiFelice::chi(std::pow(10.0, 1.5)), 3.05, 1e-14);
}

// Physical sanity over the whole working range of a riser (ε from close packing to 1, slip
// from 0 to beyond every branch switch): β finite and >= 0, and the drag force β·|w|
// never decreasing with the slip (every law's C_d·Re grows with Re, branch switches included).
TEST(DragLaws, FiniteAndForceMonotoneInSlip) {
  for (const std::string& n : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(n);
    for (double eps = 0.36; eps <= 1.0 + 1e-12; eps += 0.02) {
      const double e = std::min(eps, 1.0);
      double previous_force = 0.0;
      for (double slip = 0.0; slip < 400.0; slip = slip * 1.05 + 1e-4) {
        const double b = law->beta(input(e, slip, 1e-3));  // 1 mm: Re up to ~3e4
        ASSERT_TRUE(std::isfinite(b) && b >= 0.0) << n << " eps=" << e << " slip=" << slip;
        const double force = b * slip;
        EXPECT_GE(force, previous_force * (1 - 1e-12)) << n << " eps=" << e << " slip=" << slip;
        previous_force = force;
      }
    }
  }
}

TEST(DragLaws, BadInputNamesTheField) {
  for (const std::string& n : pcdd::drag_law_names()) {
    const auto law = pcdd::make_drag_law(n);
    EXPECT_THROW(law->beta(input(0.0, 1.0)), pcdd::InvalidArgument) << n;
    EXPECT_THROW(law->beta(input(0.5, -1.0)), pcdd::InvalidArgument) << n;
  }
}

}  // namespace
