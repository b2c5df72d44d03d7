// Drag laws vs values worked by hand from each PUBLISHED formula (not from the β rewriting
// in core/src/drag_*.cpp). The formulas, with their sources (the form as written in each law's
// header core/include/pcdd/drag/<Law>.hpp, which gives the β conversion):
//   SchillerNaumann  Schiller & Naumann, Z. Ver. Dtsch. Ing. 77 (1933) 318, in the CFD form of
//                    Gidaspow (1994): F = (π d²/8) C_d ρ w²,
//                    C_d = 24/Re (1 + 0.15 Re^0.687) | 0.44 (Re >= 1000)
//   PCDD             doc/design.md §1.2: F = (π d²/8) C_d ρ w² ε²,
//                    C_d = 24 μ ε^−3.7/(ρ w d) + 3.6 μ^0.313 ε^−4.387/(ρ w d)^0.313
//   WenYu            Wen & Yu, Chem. Eng. Prog. Symp. Ser. 62 (1966) 100, as in Gidaspow,
//                    "Multiphase Flow and Fluidization" (1994) and MFiX WEN_YU:
//                    K = 0.75 C_d(Re_s) ε φ ρ w ε^−2.65 / d,  Re_s = ε Re,  β = K V_p/φ
//   Ergun            Ergun, Chem. Eng. Prog. 48 (1952) 89, as exchange coefficient (Gidaspow
//                    1994): K = 150 φ² μ/(ε d²) + 1.75 φ ρ w / d,  β = K V_p/φ
//   Gidaspow         Ding & Gidaspow, AIChE J. 36 (1990) 523: Ergun for ε < 0.8, WenYu otherwise
//   DiFelice         Di Felice, Int. J. Multiphase Flow 20 (1994) 153, per particle (model A):
//                    F = (π d²/8) C_d ρ ε² w² ε^−χ,  C_d = (0.63 + 4.8/√Re_s)²,
//                    χ = 3.7 − 0.65 exp(−(1.5 − log10 Re_s)²/2)
//   KochHill         Hill, Koch & Ladd, J. Fluid Mech. 448 (2001) 213 and 243, extended by
//                    Benyahia, Syamlal & O'Brien, Powder Technol. 162 (2006) 166, as MFiX
//                    DRAG_TYPE KOCH_HILL: K = 18 μ ε² φ F/d² with F(φ, Re = ε Re/2),
//                    branch by branch; β = K V_p/φ
//   Beetstra         Beetstra, van der Hoef & Kuipers, AIChE J. 53 (2007) 489, monodisperse:
//                    F_d = 3π μ d ε w F, F = 10φ/ε² + ε²(1 + 1.5√φ)
//                    + 0.413 Re_s/(24 ε²) (1/ε + 3εφ + 8.4 Re_s^−0.343)/(1 + 10^(3φ) Re_s^−(1+4φ)/2)
// with ρ = 1.28 kg/m³, μ = 1.7e-5 Pa s, V_p = π d³/6, Re = ρ w d/μ (w the slip), φ = 1 − ε.
// Two tables of literals, both computed once with python3 from these formulas, printed with
// repr() (17 significant digits):
//   kHandValues  points covering Re ≈ 0.4, 4, 12 and 1506 and each law's branches (KochHill:
//                φ <= 0.01 both sides of Re_1, φ > 0.01 both sides of Re_2, φ >= 0.4);
//   kGridValues  every law on the grid of the stability matrix (tests/stability/): d = 54 µm in
//                the riser gas, ε = 0.2 (the gas side's alphaMin), 0.36 (the kernel porosity
//                floor), 0.5, just below and at 0.8 (Gidaspow's switch, from both sides),
//                1 − 66/(720·2.5³) (a lone particle's kernel porosity) and 1, slip 0 (the Stokes
//                limit), 1e-3, 0.1, 1.7 (the riser's gas) and 30 m/s. Computed with the
//                stability matrix's own Python formula of each law (its beta_law, which checked
//                pcdd::core on this grid until issue 15 moved the check here); pcdd::core agreed
//                with it to 7.7e-16 relative at every point.
// The laws are those of the registry (pcdd::drag_law_names); every one must have rows in
// kHandValues and kStokesLimits and one block in kGridValues below, or
// EveryLawHasReferenceValues fails naming it.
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

// The stability matrix's grid (see the top of the file), ε major, slip minor. Compared at 1e-12
// relative, as kHandValues (the matrix compared at 1e-10); Ergun's 0 at ε = 1, zero slip is
// compared exactly: a packed-bed law has no drag on a lone particle at rest.
struct GridValues {
  const char* law;
  double beta[7][5];
};

const double kGridPorosity[] = {0.2, 0.36, 0.5, 0.7999999990000001, 0.8, 0.9941333333333333, 1.0};
const double kGridSlip[] = {0.0, 0.001, 0.1, 1.7, 30.0};
const GridValues kGridValues[] = {
    {"SchillerNaumann",
     {
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
     }},
    {"PCDD",
     {
         {1.3346359410195412e-07, 1.3484123434645359e-07, 1.6605745600705748e-07, 3.617364278713912e-07, 1.7737440987530573e-06},
         {4.9135972644117696e-08, 4.947466106680054e-08, 5.714906874947471e-08, 1.0525611454575237e-07, 4.523936584556547e-07},
         {2.811025603236805e-08, 2.8264871529258734e-08, 3.1768334528670225e-08, 5.372980203563542e-08, 2.122024283388475e-07},
         {1.2643311314763995e-08, 1.2693663534772611e-08, 1.383460440606919e-08, 2.0986595415124347e-08, 7.259493161317068e-08},
         {1.2643311287896959e-08, 1.2693663507755336e-08, 1.3834604375647633e-08, 2.0986595363363034e-08, 7.2594931407423e-08},
         {8.738923297091168e-09, 8.768900704814642e-09, 9.448164691216448e-09, 1.3706132869707494e-08, 4.4431374693687296e-08},
         {8.65194616798629e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795818e-08},
     }},
    {"WenYu",
     {
         {6.157215019672528e-07, 6.164177637204837e-07, 6.321944959330022e-07, 7.31090985466221e-07, 1.444722095205437e-06},
         {1.2969169956849343e-07, 1.299113199349273e-07, 1.3488774107764303e-07, 1.660824507820367e-07, 3.9118159645860413e-07},
         {5.4305435034086186e-08, 5.4420678497673697e-08, 5.7032002839167894e-08, 7.340109670015791e-08, 1.915194917269089e-07},
         {1.5628789597425417e-08, 1.567459627336803e-08, 1.671253876631519e-08, 2.3218884155659014e-08, 7.016828046344663e-08},
         {1.5628789545655054e-08, 1.567459622148527e-08, 1.6712538711885582e-08, 2.3218884085264454e-08, 7.016828027785e-08},
         {8.78790843834702e-09, 8.817811151888498e-09, 9.495382628107668e-09, 1.3742741301835141e-08, 4.439142557868718e-08},
         {8.651946167986292e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795817e-08},
     }},
    {"Ergun",
     {
         {2.88398205599543e-07, 2.8840162566296944e-07, 2.887402119421834e-07, 2.942123134244298e-07, 3.9100010839166276e-07},
         {1.2817698026646357e-07, 1.2818040032988997e-07, 1.2851898660910398e-07, 1.3399108809135036e-07, 2.3077888305858334e-07},
         {7.209955139988575e-08, 7.210297146331215e-08, 7.244155774252616e-08, 7.791365922477254e-08, 1.747014541920055e-07},
         {1.8024887962626976e-08, 1.802830802605338e-08, 1.8366894305267376e-08, 2.3838995787513763e-08, 1.2062679075474674e-07},
         {1.8024887849971435e-08, 1.802830791339784e-08, 1.8366894192611835e-08, 2.3838995674858222e-08, 1.206267906420912e-07},
         {4.254801852997564e-10, 4.289002487261604e-10, 7.674865279401557e-10, 6.239588010186543e-09, 1.0302738297741953e-07},
         {0.0, 3.4200634264039927e-12, 3.420063426403993e-10, 5.814107824886787e-09, 1.0260190279211977e-07},
     }},
    {"Gidaspow",
     {
         {2.88398205599543e-07, 2.8840162566296944e-07, 2.887402119421834e-07, 2.942123134244298e-07, 3.9100010839166276e-07},
         {1.2817698026646357e-07, 1.2818040032988997e-07, 1.2851898660910398e-07, 1.3399108809135036e-07, 2.3077888305858334e-07},
         {7.209955139988575e-08, 7.210297146331215e-08, 7.244155774252616e-08, 7.791365922477254e-08, 1.747014541920055e-07},
         {1.8024887962626976e-08, 1.802830802605338e-08, 1.8366894305267376e-08, 2.3838995787513763e-08, 1.2062679075474674e-07},
         {1.5628789545655054e-08, 1.567459622148527e-08, 1.6712538711885582e-08, 2.3218884085264454e-08, 7.016828027785e-08},
         {8.78790843834702e-09, 8.817811151888498e-09, 9.495382628107668e-09, 1.3742741301835141e-08, 4.439142557868718e-08},
         {8.651946167986292e-09, 8.681505486744724e-09, 9.351295912934715e-09, 1.3549879053021738e-08, 4.384660201795817e-08},
     }},
    {"DiFelice",
     {
         {6.406252516893802e-07, 6.454116505660432e-07, 6.647166596950841e-07, 5.635172214635426e-07, 6.154648879667184e-07},
         {1.310292603843139e-07, 1.323411613162765e-07, 1.3836342315095078e-07, 1.330546929749014e-07, 2.3737946130857596e-07},
         {5.3971691582146666e-08, 5.460860982064964e-08, 5.812883636492591e-08, 6.288545234864758e-08, 1.4359709507282227e-07},
         {1.517197359668176e-08, 1.5399176966450035e-08, 1.717933290757218e-08, 2.33019479048415e-08, 7.03563097411198e-08},
         {1.517197354547635e-08, 1.539917691462354e-08, 1.717933285265028e-08, 2.3301947846236695e-08, 7.035630960643638e-08},
         {8.438874428521512e-09, 8.580281221767695e-09, 9.89968634934803e-09, 1.5197881760547763e-08, 5.0297914286316734e-08},
         {8.305868321266838e-09, 8.445474705823751e-09, 9.75428991783079e-09, 1.50269804757041e-08, 4.983822455879361e-08},
     }},
    {"KochHill",
     {
         {3.460778467194516e-07, 3.460778470385734e-07, 3.4608103793763227e-07, 3.470001087736733e-07, 6.332874829822767e-07},
         {1.5381237631975628e-07, 1.5381237689909042e-07, 1.538181696612566e-07, 1.5548665201335512e-07, 2.532684007064494e-07},
         {8.651946167986291e-08, 8.651946230215603e-08, 8.652568461109888e-08, 8.831788880705792e-08, 1.4691753749991266e-07},
         {3.016652779666756e-08, 3.016652948375124e-08, 3.018339863355931e-08, 3.504219965838398e-08, 8.156864091911174e-08},
         {3.016652769449319e-08, 3.016652938157689e-08, 3.018339853146048e-08, 3.504219957803989e-08, 8.156864080336639e-08},
         {8.550727780375806e-09, 8.55720820996987e-09, 9.198770739782117e-09, 1.1495105832467142e-08, 3.211172915082098e-08},
         {8.65194616798629e-09, 8.65259115286207e-09, 8.716444655564355e-09, 9.748420456813369e-09, 2.800149244140531e-08},
     }},
    {"Beetstra",
     {
         {3.4623992471968805e-07, 3.462399247197678e-07, 3.462399561447991e-07, 3.4634421150337214e-07, 4.614334474381497e-07},
         {1.547004397606661e-07, 1.5470043976605822e-07, 1.547009085379545e-07, 1.552684655245707e-07, 2.499445555679755e-07},
         {8.874805178945695e-08, 8.874805191781608e-08, 8.87510711530778e-08, 9.017991359296704e-08, 1.705062957222379e-07},
         {2.9031259761397473e-08, 2.9031313754632973e-08, 2.9102637595999582e-08, 3.2584558747975344e-08, 8.832421632501588e-08},
         {2.903125964653705e-08, 2.9031313639773575e-08, 2.9102637481767504e-08, 3.258455863768753e-08, 8.83242161359682e-08},
         {9.987780125456026e-09, 9.989636175698805e-09, 1.0272377284894908e-08, 1.3960897274500785e-08, 5.405718437851528e-08},
         {8.65194616798629e-09, 8.653996542830057e-09, 8.94510716927204e-09, 1.2624170357089135e-08, 5.2230674027886894e-08},
     }},
};

TEST(DragLaws, MatchPublishedValuesOnTheStabilityGrid) {
  for (const GridValues& g : kGridValues)
    for (int i = 0; i < 7; ++i)
      for (int j = 0; j < 5; ++j) {
        const double b = beta(g.law, input(kGridPorosity[i], kGridSlip[j]));
        EXPECT_NEAR(b, g.beta[i][j], 1e-12 * g.beta[i][j])
            << g.law << " at eps=" << kGridPorosity[i] << " slip=" << kGridSlip[j];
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
    const auto grid = std::count_if(std::begin(kGridValues), std::end(kGridValues),
                                    [&](const GridValues& g) { return n == g.law; });
    EXPECT_EQ(grid, 1) << "drag law " << n << " needs one block in kGridValues (tests/core/test_drag_laws.cpp)";
  }
  for (const HandValue& v : kHandValues) EXPECT_NO_THROW(pcdd::make_drag_law(v.law)) << v.law;
  for (const Limit& l : kStokesLimits) EXPECT_NO_THROW(pcdd::make_drag_law(l.law)) << l.law;
  for (const GridValues& g : kGridValues) EXPECT_NO_THROW(pcdd::make_drag_law(g.law)) << g.law;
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
