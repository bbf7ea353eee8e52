/* The C interface (bindings/c/offroad_tyre.h), from a program compiled as C99, not C++.
 *
 *   test_c_api OFFROAD_BINARY
 *
 * The reference is the command line: `offroad tyre` writes a Fy-alpha table, and the same curve
 * from the C interface must print the same text in every cell (%.9g, the CSV's format). Beside it:
 * closed forms of the soil's memory (eq. 3.2 and Wong's rebound), the symmetry of Fy in alpha, and
 * the exact messages of bad input. Prints one line per failed check; exit status 0 when all hold. */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <spawn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

#include "offroad_tyre.h"

extern char** environ;

static int failures = 0;
static int checks = 0;

#define CHECK(cond, ...)                                      \
  do {                                                        \
    ++checks;                                                 \
    if (!(cond)) {                                            \
      ++failures;                                             \
      fprintf(stderr, "%s:%d: check failed: ", __FILE__, __LINE__); \
      fprintf(stderr, __VA_ARGS__);                           \
      fprintf(stderr, "\n");                                  \
    }                                                         \
  } while (0)

static const double kDeg = 3.14159265358979323846 / 180.0;
static const char* kTyre = "7.50x18-table-4.1";
static const char* kSoil = "sandy-loam-table-4.1";

/* Runs argv[0] with its arguments, no shell between; returns its exit status (-1 if it did not run). */
static int run(char* const argv[]) {
  pid_t pid;
  if (posix_spawn(&pid, argv[0], NULL, NULL, argv, environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

/* One row of the `offroad tyre` table: the operating point and the cells as text. */
enum { COLUMNS = 13, MAX_ROWS = 256 };
typedef struct {
  char cell[COLUMNS][40];
} row_t;

/* Reads the CSV written by `offroad tyre`; returns the number of rows (header skipped), -1 on error. */
static int read_table(const char* path, row_t* rows, int max_rows) {
  FILE* f = fopen(path, "r");
  if (f == NULL) return -1;
  char line[1024];
  int n = -1; /* the header is row -1 */
  while (fgets(line, sizeof line, f) != NULL) {
    line[strcspn(line, "\r\n")] = '\0';
    if (n >= 0) {
      if (n >= max_rows) break;
      int c = 0;
      const char* p = line;
      while (c < COLUMNS) {
        const char* comma = strchr(p, ',');
        size_t len = comma ? (size_t)(comma - p) : strlen(p);
        if (len >= sizeof rows[n].cell[c]) len = sizeof rows[n].cell[c] - 1;
        memcpy(rows[n].cell[c], p, len);
        rows[n].cell[c][len] = '\0';
        ++c;
        if (comma == NULL) break;
        p = comma + 1;
      }
      if (c != COLUMNS) {
        fclose(f);
        return -1;
      }
    }
    ++n;
  }
  fclose(f);
  return n;
}

/* A value as the CSV prints it: %.9g, or empty when the model does not define it. */
static void cell_text(double v, unsigned defined, unsigned bit, char* out, size_t size) {
  if (!(defined & bit)) {
    out[0] = '\0';
    return;
  }
  snprintf(out, size, "%.9g", v);
}

/* The table's columns 4..11 against one point's forces. */
static void compare_row(const row_t* r, const offroad_forces* f, const char* what) {
  static const unsigned bits[8] = {OFFROAD_HAS_FX, OFFROAD_HAS_FY, OFFROAD_HAS_FZ, OFFROAD_HAS_MZ,
                                   OFFROAD_HAS_ROLLING_RESISTANCE, OFFROAD_HAS_SINKAGE, OFFROAD_HAS_CONTACT_LENGTH,
                                   OFFROAD_HAS_AXLE_TORQUE};
  const double values[8] = {f->fx_N, f->fy_N, f->fz_N, f->mz_Nm, f->rolling_resistance_N,
                            f->sinkage_m, f->contact_length_m, f->axle_torque_Nm};
  static const char* names[8] = {"Fx_N", "Fy_N", "Fz_N", "Mz_Nm", "rolling_resistance_N", "sinkage_m",
                                 "contact_length_m", "axle_torque_Nm"};
  for (int k = 0; k < 8; ++k) {
    char text[40];
    cell_text(values[k], f->defined, bits[k], text, sizeof text);
    CHECK(strcmp(text, r->cell[4 + k]) == 0, "%s, %s at alpha %s deg: C '%s', offroad tyre '%s'", what, names[k],
          r->cell[3], text, r->cell[4 + k]);
    /* An undefined quantity is NaN, never a number that looks real. */
    if (!(f->defined & bits[k])) CHECK(isnan(values[k]), "%s: %s undefined but not NaN", what, names[k]);
  }
}

static offroad_tyre* make(const char* model) {
  offroad_tyre* t = NULL;
  const offroad_status s = offroad_tyre_create(model, kTyre, kSoil, NULL, 0, &t);
  CHECK(s == OFFROAD_OK && t != NULL, "offroad_tyre_create(%s): %d %s", model ? model : "NULL", (int)s, offroad_last_error());
  return t;
}

/* A Fy-alpha curve of `model` three ways (one array call without a wheel, point by point with a
 * wheel, from the files' text), each against the command's table rows [first, first + n). */
static void check_curve(const char* model, const row_t* rows, int first, int n, const char* tyre_text,
                        const char* soil_text) {
  offroad_tyre* t = make(model);
  if (t == NULL) return;
  CHECK(strcmp(offroad_tyre_model(t), model) == 0, "model name '%s'", offroad_tyre_model(t));
  double slip[MAX_ROWS], alpha[MAX_ROWS], load[MAX_ROWS];
  double fx[MAX_ROWS], fy[MAX_ROWS], fz[MAX_ROWS], mz[MAX_ROWS], rr[MAX_ROWS], z[MAX_ROWS], l[MAX_ROWS], tq[MAX_ROWS];
  int status[MAX_ROWS];
  for (int i = 0; i < n; ++i) {
    const row_t* r = &rows[first + i];
    CHECK(strcmp(r->cell[0], model) == 0, "row %d is model '%s', not '%s'", first + i, r->cell[0], model);
    load[i] = strtod(r->cell[1], NULL);
    slip[i] = strtod(r->cell[2], NULL);
    /* The table's angle column is in degrees, printed to 9 digits: the points it was made at are
     * the --alpha list's, which this test gives as whole degrees. */
    alpha[i] = strtod(r->cell[3], NULL) * kDeg;
  }
  const offroad_point_arrays points = {slip, alpha, load, NULL};
  const offroad_force_arrays out = {fx, fy, fz, mz, rr, tq, z, l, NULL, NULL, status};
  offroad_status s = offroad_evaluate_array(t, NULL, (size_t)n, &points, &out);
  CHECK(s == OFFROAD_OK, "%s: offroad_evaluate_array: %d %s", model, (int)s, offroad_last_error());
  for (int i = 0; i < n; ++i) {
    offroad_forces f;
    f.fx_N = fx[i], f.fy_N = fy[i], f.fz_N = fz[i], f.mz_Nm = mz[i], f.rolling_resistance_N = rr[i];
    f.sinkage_m = z[i], f.contact_length_m = l[i], f.axle_torque_Nm = tq[i];
    /* The array form has no mask: NaN is what undefined is. */
    f.defined = (isnan(fx[i]) ? 0u : OFFROAD_HAS_FX) | (isnan(fy[i]) ? 0u : OFFROAD_HAS_FY) |
                (isnan(fz[i]) ? 0u : OFFROAD_HAS_FZ) | (isnan(mz[i]) ? 0u : OFFROAD_HAS_MZ) |
                (isnan(rr[i]) ? 0u : OFFROAD_HAS_ROLLING_RESISTANCE) | (isnan(z[i]) ? 0u : OFFROAD_HAS_SINKAGE) |
                (isnan(l[i]) ? 0u : OFFROAD_HAS_CONTACT_LENGTH) | (isnan(tq[i]) ? 0u : OFFROAD_HAS_AXLE_TORQUE);
    CHECK(status[i] == OFFROAD_SOLVE_OK, "%s: point %d status %d", model, i, status[i]);
    compare_row(&rows[first + i], &f, "array");
  }

  /* A wheel carries its warm start from point to point: along one line that is what the table does. */
  offroad_wheel* w = NULL;
  CHECK(offroad_wheel_create(t, &w) == OFFROAD_OK && w != NULL, "offroad_wheel_create: %s", offroad_last_error());
  for (int i = 0; i < n && w != NULL; ++i) {
    const offroad_point p = {slip[i], alpha[i], load[i], 1.0};
    offroad_forces f;
    s = offroad_evaluate(t, w, &p, &f);
    CHECK(s == OFFROAD_OK, "%s: offroad_evaluate: %d %s", model, (int)s, offroad_last_error());
    compare_row(&rows[first + i], &f, "wheel");
  }
  offroad_wheel_free(w);

  /* Fy is odd in alpha on a symmetric tyre (the curve runs from -30 to 30 deg, evenly). The spoke
   * model solves its load to 1e-5 W (tyre/spoke_hard.h kLoadTolerance) from a warm start that comes
   * from the other side at -alpha than at +alpha, so each side may be off by about 1e-5 of Fy. */
  for (int i = 0; i < n; ++i) {
    const int j = n - 1 - i;
    CHECK(fabs(fy[i] + fy[j]) <= 2e-5 * fabs(fy[i]) + 1e-9, "%s: Fy(%g deg) = %.9g, Fy(%g deg) = %.9g", model,
          alpha[i] / kDeg, fy[i], alpha[j] / kDeg, fy[j]);
  }
  /* Fy grows with alpha from 0 (the seed's curves, Figs. 4.x and 5.x). */
  CHECK(fy[n / 2] == 0.0 && fy[n / 2 + 1] > 0.0 && fy[n - 1] > fy[n / 2 + 1], "%s: Fy(0) = %g, Fy(2 deg) = %g, Fy(30 deg) = %g",
        model, fy[n / 2], fy[n / 2 + 1], fy[n - 1]);

  /* The same model from the files' YAML text gives the same numbers, bit for bit. */
  offroad_tyre* from_text = NULL;
  s = offroad_tyre_create_from_text(model, tyre_text, soil_text, NULL, 0, &from_text);
  CHECK(s == OFFROAD_OK, "offroad_tyre_create_from_text: %d %s", (int)s, offroad_last_error());
  if (from_text != NULL) {
    double fy_text[MAX_ROWS];
    const offroad_force_arrays out_text = {NULL, fy_text, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
    CHECK(offroad_evaluate_array(from_text, NULL, (size_t)n, &points, &out_text) == OFFROAD_OK, "from text: %s",
          offroad_last_error());
    CHECK(memcmp(fy_text, fy, sizeof(double) * (size_t)n) == 0, "%s: Fy from the YAML text differs from the file's", model);
    offroad_tyre_free(from_text);
  }
  offroad_tyre_free(t);
}

static char* read_text(const char* path) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) return NULL;
  static char buffers[2][16384];
  static int next = 0;
  char* b = buffers[next++ % 2];
  const size_t n = fread(b, 1, sizeof buffers[0] - 1, f);
  b[n] = '\0';
  fclose(f);
  return b;
}

/* Eq. 3.2 and Wong's rebound, computed here from the soil file's numbers: Table 4.1's loam, K_c =
 * 1.72 kN/m^1.9, K_phi = 1515 kN/m^2.9, n = 0.9; k_0 = 0, A_u = 295 500 kN/m^4; the tyre's b = 0.204 m. */
static void check_soil_press(void) {
  offroad_tyre* t = make("spoke");
  if (t == NULL) return;
  const double b = 0.204, n = 0.9, k = 1.72e3 / b + 1515e3, a_u = 295500e3;
  CHECK(offroad_tyre_width(t) == b, "contact width %g", offroad_tyre_width(t));
  offroad_soil_cell cell = {0.0, 0.0, 0.0};
  CHECK(offroad_soil_press(t, &cell, 0.04) == OFFROAD_OK, "press: %s", offroad_last_error());
  const double p1 = k * pow(0.04, n);
  CHECK(fabs(cell.pressure_Pa - p1) <= 1e-9 * p1 && cell.deepest_m == 0.04, "virgin to 4 cm: p %.9g against k z^n %.9g",
        cell.pressure_Pa, p1);
  const double rut1 = 0.04 - p1 / (a_u * 0.04);
  CHECK(fabs(cell.rut_m - rut1) <= 1e-12, "rut %.9g against z - p/k_u %.9g", cell.rut_m, rut1);
  /* Pressed again, shallower: an elastic reload leaves it as it was. */
  offroad_soil_cell again = cell;
  CHECK(offroad_soil_press(t, &again, 0.03) == OFFROAD_OK && again.deepest_m == cell.deepest_m &&
            again.pressure_Pa == cell.pressure_Pa,
        "a shallower pass changed the cell: %g %g", again.deepest_m, again.pressure_Pa);
  /* Deeper: loaded on along eq. 3.2 from where it was. */
  CHECK(offroad_soil_press(t, &again, 0.05) == OFFROAD_OK, "press: %s", offroad_last_error());
  const double p2 = p1 + k * (pow(0.05, n) - pow(0.04, n));
  CHECK(fabs(again.pressure_Pa - p2) <= 1e-9 * p2 && again.deepest_m == 0.05, "on to 5 cm: p %.9g against %.9g",
        again.pressure_Pa, p2);
  offroad_tyre_free(t);
}

/* A wheel on soil pressed before: `offroad tyre --history` is the reference; and it sinks less. */
static void check_history(const row_t* rows, int n_rows, double deepest, double pressure) {
  offroad_tyre* t = make("spoke");
  if (t == NULL) return;
  offroad_wheel* w = NULL;
  CHECK(offroad_wheel_create(t, &w) == OFFROAD_OK, "wheel: %s", offroad_last_error());
  const offroad_soil_row row = {1.0, deepest, pressure};
  CHECK(offroad_wheel_set_soil_history(w, &row, 1, 0.0, 0.05) == OFFROAD_OK, "history: %s", offroad_last_error());
  for (int i = 0; i < n_rows; ++i) {
    const offroad_point p = {strtod(rows[i].cell[2], NULL), strtod(rows[i].cell[3], NULL) * kDeg,
                             strtod(rows[i].cell[1], NULL), 1.0};
    offroad_forces with, fresh;
    CHECK(offroad_evaluate(t, w, &p, &with) == OFFROAD_OK, "with history: %s", offroad_last_error());
    compare_row(&rows[i], &with, "history");
    CHECK(offroad_evaluate(t, NULL, &p, &fresh) == OFFROAD_OK, "fresh: %s", offroad_last_error());
    /* Wong: the second pass sinks less below the rut than the first did below the surface (it
     * reloads along the stiff rebound line first), and rolls more easily. The rut is z_u - p_u / k_u
     * with k_u = k_0 + A_u z_u of the soil file (k_0 = 0, A_u = 295 500 kN/m^4). */
    const double rut = deepest - pressure / (295500e3 * deepest);
    CHECK(with.sinkage_m > rut && with.sinkage_m - rut < fresh.sinkage_m,
          "sinkage below the %.6g m rut %.6g m, on fresh soil %.6g m", rut, with.sinkage_m - rut, fresh.sinkage_m);
    CHECK(with.rolling_resistance_N < fresh.rolling_resistance_N, "rolling resistance %.6g N on the pressed soil, %.6g N fresh",
          with.rolling_resistance_N, fresh.rolling_resistance_N);
  }
  offroad_wheel_free(w);
  offroad_tyre_free(t);
}

static void check_errors(void) {
  offroad_tyre* t = (offroad_tyre*)&t; /* not NULL, to see it set to NULL */
  CHECK(offroad_tyre_create("magic", kTyre, kSoil, NULL, 0, &t) == OFFROAD_BAD_INPUT && t == NULL, "unknown model");
  CHECK(strncmp(offroad_last_error(), "offroad_tyre_create: error: model = 'magic': unknown model (known: empirical, ",
                strlen("offroad_tyre_create: error: model = 'magic': unknown model (known: empirical, ")) == 0,
        "message '%s'", offroad_last_error());

  CHECK(offroad_tyre_create("spoke", "no-such-tyre", kSoil, NULL, 0, &t) == OFFROAD_BAD_INPUT, "unknown tyre");
  CHECK(strstr(offroad_last_error(), "offroad_tyre_create: error: tyre = 'no-such-tyre': ") == offroad_last_error(),
        "message '%s'", offroad_last_error());

  const char* bad_set[] = {"soil.cohesion=-4 kPa"};
  CHECK(offroad_tyre_create("spoke", kTyre, kSoil, bad_set, 1, &t) == OFFROAD_BAD_INPUT, "bad set");
  CHECK(strcmp(offroad_last_error(), "--set soil.cohesion: error: cohesion = '-4 kPa': must be >= 0 Pa") == 0,
        "message '%s'", offroad_last_error());
  const char* bad_prefix[] = {"wheel.radius=1 m"};
  CHECK(offroad_tyre_create("spoke", kTyre, kSoil, bad_prefix, 1, &t) == OFFROAD_BAD_INPUT, "bad prefix");
  CHECK(strcmp(offroad_last_error(),
               "offroad_tyre_create: error: --set = 'wheel.radius=1 m': prefix 'wheel' must be tyre or soil") == 0,
        "message '%s'", offroad_last_error());

  /* A document in memory is named in messages, with line and column. */
  const char* soil_text = "kind: soil\nname: bad-loam\ncohesion: -4 kPa\n";
  CHECK(offroad_tyre_create_from_text("spoke", "kind: tyre\nbase: 7.50x18-table-4.1\n", soil_text, NULL, 0, &t) ==
            OFFROAD_BAD_INPUT,
        "bad soil text");
  CHECK(strcmp(offroad_last_error(), "<soil text>:3:11: error: cohesion = '-4 kPa': must be >= 0 Pa") == 0, "message '%s'",
        offroad_last_error());
  CHECK(offroad_tyre_create_from_text("spoke", "kind: tyre\n  : [\n", "kind: soil\n", NULL, 0, &t) == OFFROAD_BAD_INPUT,
        "YAML syntax");
  CHECK(strncmp(offroad_last_error(), "<tyre text>:", 12) == 0, "message '%s'", offroad_last_error());

  CHECK(offroad_tyre_create("spoke", NULL, kSoil, NULL, 0, &t) == OFFROAD_BAD_ARGUMENT && t == NULL, "NULL tyre");
  CHECK(offroad_tyre_create("spoke", kTyre, kSoil, NULL, 0, NULL) == OFFROAD_BAD_ARGUMENT, "NULL out");

  t = make("extended");
  if (t == NULL) return;
  offroad_forces f;
  const offroad_point slip_too_big = {1.5, 0.0, 5200.0, 1.0};
  CHECK(offroad_evaluate(t, NULL, &slip_too_big, &f) == OFFROAD_BAD_INPUT, "slip 1.5");
  CHECK(strcmp(offroad_last_error(), "offroad_evaluate: error: slip = '1.5': must be in [-1, 1]") == 0, "message '%s'",
        offroad_last_error());
  const offroad_point no_load = {0.1, 0.0, 0.0, 1.0};
  CHECK(offroad_evaluate(t, NULL, &no_load, &f) == OFFROAD_BAD_INPUT, "load 0");
  CHECK(strcmp(offroad_last_error(), "offroad_evaluate: error: load_N = '0': must be > 0") == 0, "message '%s'",
        offroad_last_error());
  const offroad_point nan_angle = {0.1, NAN, 5200.0, 1.0};
  CHECK(offroad_evaluate(t, NULL, &nan_angle, &f) == OFFROAD_BAD_INPUT, "alpha NaN");
  CHECK(strcmp(offroad_last_error(), "offroad_evaluate: error: slip_angle_rad = 'nan': must be finite") == 0,
        "message '%s'", offroad_last_error());
  /* An array is checked whole before any point is evaluated, and names the point. */
  double s3[3] = {0.1, 0.2, 0.3}, a3[3] = {0.0, 2.0, 0.0}, w3[3] = {5200.0, 5200.0, 5200.0}, fy3[3] = {7.0, 7.0, 7.0};
  const offroad_point_arrays p3 = {s3, a3, w3, NULL};
  const offroad_force_arrays o3 = {NULL, fy3, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL, NULL};
  CHECK(offroad_evaluate_array(t, NULL, 3, &p3, &o3) == OFFROAD_BAD_INPUT && fy3[0] == 7.0, "alpha 2 rad in an array");
  CHECK(strcmp(offroad_last_error(),
               "offroad_evaluate_array point 1: error: slip_angle_rad = '2': must be in (-1.57079633, 1.57079633)") == 0,
        "message '%s'", offroad_last_error());
  CHECK(offroad_evaluate(t, NULL, NULL, &f) == OFFROAD_BAD_ARGUMENT, "NULL point");

  /* A wheel belongs to its model. */
  offroad_tyre* other = make("extended");
  offroad_wheel* w = NULL;
  CHECK(offroad_wheel_create(other, &w) == OFFROAD_OK, "wheel");
  const offroad_point ok = {0.1, 0.0, 5200.0, 1.0};
  CHECK(offroad_evaluate(t, w, &ok, &f) == OFFROAD_BAD_ARGUMENT, "a wheel of another model");
  /* A hard surface keeps no history; a history of too many rows is refused. */
  offroad_soil_row rows[2] = {{1.0, 0.05, 1e5}, {1.5, 0.05, 1e5}};
  CHECK(offroad_wheel_set_soil_history(w, rows, 2, 0.0, 0.05) == OFFROAD_BAD_INPUT, "weight 1.5");
  CHECK(strcmp(offroad_last_error(), "offroad_wheel_set_soil_history row 1: error: weight = '1.5': must be in [0, 1]") == 0,
        "message '%s'", offroad_last_error());
  CHECK(offroad_wheel_set_soil_history(w, rows, offroad_soil_max_rows() + 1, 0.0, 0.05) == OFFROAD_BAD_INPUT, "rows");
  offroad_wheel_free(w);
  offroad_tyre_free(other);
  offroad_tyre* hard = NULL;
  CHECK(offroad_tyre_create("spoke", kTyre, "asphalt-dry", NULL, 0, &hard) == OFFROAD_OK, "asphalt: %s",
        offroad_last_error());
  if (hard != NULL) {
    CHECK(offroad_wheel_create(hard, &w) == OFFROAD_OK, "wheel");
    CHECK(offroad_wheel_set_soil_history(w, rows, 1, 0.0, 0.05) == OFFROAD_BAD_INPUT, "history on asphalt");
    CHECK(strstr(offroad_last_error(), "is a hard surface: it keeps no history") != NULL, "message '%s'",
          offroad_last_error());
    offroad_wheel_free(w);
    offroad_tyre_free(hard);
  }
  offroad_tyre_free(t);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    fprintf(stderr, "usage: test_c_api OFFROAD_BINARY SOURCE_DIR\n");
    return 2;
  }
  char dir[] = "/tmp/offroad-c-api-XXXXXX";
  if (mkdtemp(dir) == NULL) {
    perror("mkdtemp");
    return 1;
  }
  char curve[256], history[256];
  snprintf(curve, sizeof curve, "%s/fy_alpha.csv", dir);
  snprintf(history, sizeof history, "%s/history.csv", dir);

  /* The reference: -30 to 30 deg in 2 deg steps, 10 % slip, 5.2 kN (Table 4.1's load). */
  char* curve_argv[] = {argv[1], "tyre", "--model", "spoke,extended", "--tyre", (char*)kTyre, "--soil", (char*)kSoil,
                        "--load", "5.2 kN", "--slip", "0.1", "--alpha", "-30:30:2 deg", "--out", curve, NULL};
  CHECK(run(curve_argv) == 0, "offroad tyre did not run");
  /* Soil pressed before to 6 cm at 120 kPa: deeper than this tyre sinks on it, so every spoke reloads. */
  char* history_argv[] = {argv[1], "tyre", "--model", "spoke", "--tyre", (char*)kTyre, "--soil", (char*)kSoil,
                          "--load", "5.2 kN", "--slip", "0.1", "--alpha", "0:10:5 deg", "--history", "6 cm, 120 kPa",
                          "--out", history, NULL};
  CHECK(run(history_argv) == 0, "offroad tyre --history did not run");

  static row_t rows[MAX_ROWS], history_rows[MAX_ROWS];
  const int n = read_table(curve, rows, MAX_ROWS);
  CHECK(n == 62, "the table has %d rows, not 2 x 31", n);
  const int nh = read_table(history, history_rows, MAX_ROWS);
  CHECK(nh == 3, "the history table has %d rows, not 3", nh);

  char tyre_path[512], soil_path[512];
  snprintf(tyre_path, sizeof tyre_path, "%s/scenarios/tyres/%s.yaml", argv[2], kTyre);
  snprintf(soil_path, sizeof soil_path, "%s/scenarios/soils/%s.yaml", argv[2], kSoil);
  const char* tyre_text = read_text(tyre_path);
  const char* soil_text = read_text(soil_path);
  CHECK(tyre_text != NULL && soil_text != NULL, "cannot read %s or %s", tyre_path, soil_path);

  if (n == 62 && tyre_text && soil_text) {
    check_curve("spoke", rows, 0, 31, tyre_text, soil_text);
    check_curve("extended", rows, 31, 31, tyre_text, soil_text);
  }
  if (nh == 3) check_history(history_rows, nh, 0.06, 120e3);
  check_soil_press();
  check_errors();

  /* The default model is the spoke model, and the registry names it. */
  CHECK(strcmp(offroad_default_model(), "spoke") == 0, "default model '%s'", offroad_default_model());
  int found = 0;
  for (int i = 0; i < offroad_model_count(); ++i) found += strcmp(offroad_model_name(i), "extended") == 0;
  CHECK(found == 1 && offroad_model_name(offroad_model_count()) == NULL, "model list");

  remove(curve);
  remove(history);
  rmdir(dir);
  printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
