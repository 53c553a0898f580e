#pragma once
// The paper's reported numbers, as docs/model.md section 10 restates them, for the side-by-side
// report. These are what the paper says, not targets: nothing is tuned to them.
#include <array>

namespace bubbledem::study::paper {

constexpr double kTerminalVelocity_mm_s = 12.42;
constexpr std::array<double, 3> kTheta_deg = {35.6, 55.4, 85.7};
constexpr std::array<const char*, 6> kIrregular = {"irregular-a", "irregular-b", "irregular-c",
                                                   "irregular-d", "irregular-e", "irregular-f"};

// Critical collision angle phi_c (deg).
constexpr double kPhiE_55 = 45.30;  // Figure 10
constexpr double kPhiA_55 = 51.12, kPhiF_55 = 57.73;
constexpr double kPhiDropSphere = 18.02;  // phi_c(35.6) - phi_c(85.7)
constexpr std::array<double, 6> kPhiDrop = {12.12, 11.97, 11.92, 11.85, 11.66, 10.65};
constexpr std::array<double, 3> kPhiIrregularMinusSphere = {8.59, 11.72, 18.46};

// Capture probability P_cap (percent, and percentage points for differences).
constexpr double kPDropSphere = 28.47;
constexpr std::array<double, 6> kPDrop = {21.25, 20.26, 19.91, 19.15, 18.24, 16.51};
constexpr std::array<double, 3> kPIrregularMinusSphere = {13.47, 17.28, 22.75};
constexpr double kPA_55 = 55.83, kPF_55 = 67.50;

// Critical induction time tau_c (ms).
constexpr double kTauSphere_55 = 136, kTauA_55 = 99.33, kTauF_55 = 78;
constexpr std::array<double, 3> kTauSphereMinusIrregular = {44.60, 46.33, 54.44};

// Figure 7, theta = 55.4 deg (speeds in mm/s, times in ms).
struct Figure7 {
  const char* shape;
  double phi_deg, speed_C, speed_D, speed_E, max_speed, C_to_E_ms;
};
constexpr Figure7 kFig7Sphere{"sphere", 41.52, 7.51, 11.40, 4.70, 12.72, 136};
constexpr Figure7 kFig7E{"irregular-e", 41.74, 7.87, 12.93, 4.50, 12.32, 78};
constexpr std::array<double, 4> kFig7E_DtoE = {12.11, 3.73, 11.55, 4.50};

}  // namespace bubbledem::study::paper
