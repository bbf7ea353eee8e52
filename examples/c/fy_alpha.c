/* A Fy-alpha curve from C through liboffroad_c (bindings/c/offroad_tyre.h), printed as CSV.
 *
 *   build/bin/offroad_c_fy_alpha [MODEL [TYRE [SOIL [LOAD_N [SLIP]]]]]
 *   build/bin/offroad_c_fy_alpha extended 7.50x18-table-4.1 sandy-loam-table-4.1 5200 0.1
 *
 * The defaults are the default (spoke) model with the tyre and soil of the seed's Table 4.1, at
 * 5.2 kN and 10 % slip, over slip angles 0 to 30 deg. Exit status: 0 done, 2 bad input, 3 a solver
 * failed somewhere (the values are still printed), 1 anything else. */
#include <stdio.h>
#include <stdlib.h>

#include "offroad_tyre.h"

#define POINTS 31

int main(int argc, char** argv) {
  const char* model = argc > 1 ? argv[1] : NULL; /* NULL: the default model */
  const char* tyre_name = argc > 2 ? argv[2] : "7.50x18-table-4.1";
  const char* soil_name = argc > 3 ? argv[3] : "sandy-loam-table-4.1";
  const double load_N = argc > 4 ? strtod(argv[4], NULL) : 5200.0;
  const double slip = argc > 5 ? strtod(argv[5], NULL) : 0.1;
  const double deg = 3.14159265358979323846 / 180.0;

  offroad_tyre* tyre = NULL;
  offroad_status status = offroad_tyre_create(model, tyre_name, soil_name, NULL, 0, &tyre);
  if (status != OFFROAD_OK) {
    fprintf(stderr, "%s\n", offroad_last_error());
    return status == OFFROAD_BAD_INPUT ? 2 : 1;
  }

  double slips[POINTS], alphas[POINTS], loads[POINTS], fx[POINTS], fy[POINTS], mz[POINTS];
  int solve[POINTS];
  for (int i = 0; i < POINTS; ++i) {
    slips[i] = slip;
    alphas[i] = i * deg;
    loads[i] = load_N;
  }
  const offroad_point_arrays points = {slips, alphas, loads, NULL};
  offroad_force_arrays out = {0};
  out.fx_N = fx;
  out.fy_N = fy;
  out.mz_Nm = mz;
  out.status = solve;
  /* No wheel: each line of points of one load and slip is warm-started along itself, as
   * `offroad tyre` tabulates. */
  status = offroad_evaluate_array(tyre, NULL, POINTS, &points, &out);
  if (status != OFFROAD_OK && status != OFFROAD_SOLVER_WARNING) {
    fprintf(stderr, "%s\n", offroad_last_error());
    offroad_tyre_free(tyre);
    return status == OFFROAD_BAD_INPUT ? 2 : 1;
  }
  if (status == OFFROAD_SOLVER_WARNING) fprintf(stderr, "%s\n", offroad_last_error());

  printf("# %s on %s, tyre %s, load %g N, slip %g\n", offroad_tyre_model(tyre), offroad_tyre_soil_name(tyre),
         offroad_tyre_tyre_name(tyre), load_N, slip);
  printf("slip_angle_deg,Fy_N,Fx_N,Mz_Nm,status\n");
  for (int i = 0; i < POINTS; ++i) printf("%d,%.9g,%.9g,%.9g,%d\n", i, fy[i], fx[i], mz[i], solve[i]);
  offroad_tyre_free(tyre);
  return status == OFFROAD_SOLVER_WARNING ? 3 : 0;
}
