/* offroad_tyre.h: the tyre-soil models of offroad, from C (or anything that calls C).
 *
 * A vehicle simulator of one's own gets the seed's models (docs/models.md) without the tractor: make
 * a model on a tyre and a soil, give each wheel a handle for its warm start and its soil history,
 * and evaluate operating points. Link with liboffroad_c (built into build/lib); the example is
 * examples/c/fy_alpha.c.
 *
 * Units are SI throughout: N, m, rad, m/s, Pa, N m. The axis system and signs are those of
 * tyre/tyre_model.h (ISO 8855, Z up): Fx > 0 drives; Fy > 0 for alpha > 0; Mz about +Z.
 * Slip s: eq. 4.8 / 4.9 of the seed, in [-1, 1]; -1 is a locked wheel.
 *
 * Errors: every function that can fail returns an offroad_status. OFFROAD_OK is 0; for any other
 * code, offroad_last_error() gives a one-line message (for bad input in a file:
 * "FILE:LINE:COLUMN: error: KEY = 'VALUE': RULE"), kept per thread until that thread's next failing
 * call. No C++ exception ever crosses this interface.
 *
 * Threads: a model is read-only once made, so one model may be evaluated from many threads at
 * once, each thread with its own wheels. A wheel belongs to one thread at a time.
 */
#ifndef OFFROAD_TYRE_H
#define OFFROAD_TYRE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum offroad_status {
  OFFROAD_OK = 0,
  OFFROAD_BAD_INPUT = 2,      /* a file, a name, a key or an operating point was refused: nothing was made */
  OFFROAD_SOLVER_WARNING = 3, /* values were filled, but a solver failed at some point (its status says which) */
  OFFROAD_BAD_ARGUMENT = 4,   /* a null pointer or a size the interface cannot take */
  OFFROAD_OUT_OF_MEMORY = 5,
  OFFROAD_INTERNAL_ERROR = 6  /* a defect of offroad: please report the message */
} offroad_status;

/* Per point: how the model's solver ended (tyre::SolveStatus). */
typedef enum offroad_solve_status {
  OFFROAD_SOLVE_OK = 0,
  OFFROAD_SOLVE_NOT_CONVERGED = 1, /* an iteration hit its limit; values are its last iterate */
  OFFROAD_SOLVE_NO_BRACKET = 2     /* a root was not bracketed; values are a fallback */
} offroad_solve_status;

/* A model of one tyre on one soil. Read-only once made. */
typedef struct offroad_tyre offroad_tyre;
/* One wheel's state between calls: its warm start and the soil's history under its patch. */
typedef struct offroad_wheel offroad_wheel;

/* An operating point (tyre::OperatingPoint). */
typedef struct offroad_point {
  double slip;           /* s, eq. 4.8 / 4.9, in [-1, 1] */
  double slip_angle_rad; /* alpha, in (-pi/2, pi/2) */
  double load_N;         /* W, vertical load, > 0 */
  double speed_mps;      /* U, forward speed of the wheel centre, >= 0 (used by the spoke models) */
} offroad_point;

/* Bits of offroad_forces.defined: which quantities the model gives at that point. A quantity a
 * model does not define is NaN and its bit is clear (the CSV of `offroad tyre` leaves it empty). */
enum {
  OFFROAD_HAS_FX = 1u << 0,
  OFFROAD_HAS_FY = 1u << 1,
  OFFROAD_HAS_FZ = 1u << 2,
  OFFROAD_HAS_MZ = 1u << 3,
  OFFROAD_HAS_ROLLING_RESISTANCE = 1u << 4,
  OFFROAD_HAS_AXLE_TORQUE = 1u << 5,
  OFFROAD_HAS_SINKAGE = 1u << 6,
  OFFROAD_HAS_CONTACT_LENGTH = 1u << 7,
  OFFROAD_HAS_TYRE_DEFLECTION = 1u << 8,
  OFFROAD_HAS_CONTACT_OFFSET = 1u << 9
};

/* The forces on the tyre from the ground at one point (tyre::TyreForces). */
typedef struct offroad_forces {
  double fx_N;                 /* net longitudinal force: thrust less the compaction resistance */
  double fy_N;                 /* lateral force */
  double fz_N;                 /* vertical load carried */
  double mz_Nm;                /* moment about +Z at the contact centre */
  double rolling_resistance_N; /* compaction resistance alone, already part of fx_N (> 0 opposes rolling) */
  double axle_torque_Nm;       /* torque the axle must supply at steady state (> 0 driving) */
  double sinkage_m;            /* below the original surface */
  double contact_length_m;
  double tyre_deflection_m;    /* the carcass's own radial deflection */
  double contact_offset_m;     /* contact centre ahead of the point below the wheel centre */
  unsigned defined;            /* OFFROAD_HAS_* bits */
  int status;                  /* offroad_solve_status */
} offroad_forces;

/* Arrays for many points: n entries each, owned by the caller. In offroad_point_arrays, speed_mps
 * may be NULL (1 m/s everywhere). In offroad_force_arrays any pointer may be NULL: that quantity is
 * not written; undefined quantities are written as NaN. */
typedef struct offroad_point_arrays {
  const double* slip;
  const double* slip_angle_rad;
  const double* load_N;
  const double* speed_mps;
} offroad_point_arrays;

typedef struct offroad_force_arrays {
  double* fx_N;
  double* fy_N;
  double* fz_N;
  double* mz_Nm;
  double* rolling_resistance_N;
  double* axle_torque_Nm;
  double* sinkage_m;
  double* contact_length_m;
  double* tyre_deflection_m;
  double* contact_offset_m;
  int* status; /* offroad_solve_status */
} offroad_force_arrays;

/* The message of this thread's last failing call ("" if none). Valid until its next failing call. */
const char* offroad_last_error(void);
/* The library's version, as `offroad --version` prints it. */
const char* offroad_version(void);

/* The registered models: count, and the name of the i-th (NULL past the end). The default, the
 * multi-spoke model of chapter 5, is offroad_default_model(). */
int offroad_model_count(void);
const char* offroad_model_name(int i);
const char* offroad_default_model(void);

/* Makes `model` (a registered name; NULL or "" for the default) on a tyre and a soil, each a name of
 * the shipped catalogue (`offroad list tyres`, `offroad list soils`) or a path to a YAML file.
 * `sets` are n_sets overrides as the command line's --set takes them: "tyre.KEY=VALUE" or
 * "soil.KEY=VALUE", values with units ("tyre.inflation_pressure=120 kPa"). On success *out is the
 * new model, to be freed with offroad_tyre_free; on failure *out is NULL. */
offroad_status offroad_tyre_create(const char* model, const char* tyre, const char* soil, const char* const* sets,
                                   size_t n_sets, offroad_tyre** out);
/* The same from the files' YAML text in memory (documents of kind: tyre and kind: soil); a base: key
 * names a catalogue entry or a path relative to the working folder. Messages name the documents
 * "<tyre text>" and "<soil text>". */
offroad_status offroad_tyre_create_from_text(const char* model, const char* tyre_yaml, const char* soil_yaml,
                                             const char* const* sets, size_t n_sets, offroad_tyre** out);
void offroad_tyre_free(offroad_tyre* tyre); /* NULL is fine */

/* The model's name, the tyre file's name, the soil file's name (valid while the model lives). */
const char* offroad_tyre_model(const offroad_tyre* tyre);
const char* offroad_tyre_tyre_name(const offroad_tyre* tyre);
const char* offroad_tyre_soil_name(const offroad_tyre* tyre);
/* The tyre's unloaded radius R and contact width b, m. */
double offroad_tyre_radius(const offroad_tyre* tyre);
double offroad_tyre_width(const offroad_tyre* tyre);

/* A wheel of that model: a cold warm start and fresh soil under it. Free with offroad_wheel_free. */
offroad_status offroad_wheel_create(const offroad_tyre* tyre, offroad_wheel** out);
void offroad_wheel_free(offroad_wheel* wheel); /* NULL is fine */
/* Forgets the warm start (the next point starts cold), keeping the soil history. */
void offroad_wheel_reset(offroad_wheel* wheel);

/* One point. With a wheel, the model starts from the wheel's last solution and reads the wheel's
 * soil history; wheel may be NULL (cold start, fresh soil). Returns OFFROAD_SOLVER_WARNING when the
 * solver failed there (values filled, status set), OFFROAD_BAD_INPUT for a point out of range. */
offroad_status offroad_evaluate(const offroad_tyre* tyre, offroad_wheel* wheel, const offroad_point* point,
                                offroad_forces* out);

/* n points in order. With a wheel, one warm start is carried through all of them, as a wheel
 * carries it from step to step. With wheel NULL they are evaluated as `offroad tyre` tabulates: a
 * run of points with the same load, slip and speed is a line with its own warm start, each line
 * starting cold, so that a table equals the command's to the last digit (this form allocates its
 * working arrays; the wheel form allocates nothing). Every point is checked
 * before any is evaluated; OFFROAD_SOLVER_WARNING when any point's solver failed (the first is
 * named in the message). */
offroad_status offroad_evaluate_array(const offroad_tyre* tyre, offroad_wheel* wheel, size_t n,
                                      const offroad_point_arrays* points, const offroad_force_arrays* out);

/* --- The soil's memory (docs/models.md section 12), for a terrain kept by the caller. ---
 * A patch of soil remembers the deepest sinkage it reached z_u and the pressure p_u it carried
 * there. The caller keeps them in its terrain, gives a wheel the history along its track before an
 * evaluation, and after it presses its cells to the sinkage the model reported. */
typedef struct offroad_soil_row {
  double weight;      /* share of the tyre's width over soil with a history, [0, 1] */
  double deepest_m;   /* z_u, mean over that share, >= 0 */
  double pressure_Pa; /* p_u, mean over that share, >= 0 */
} offroad_soil_row;

/* The most rows a history may have. */
int offroad_soil_max_rows(void);

/* The history under the wheel's patch from now on: n_rows rows, spacing_m apart along the wheel's
 * heading, row 0 first_m ahead of the point below the wheel centre (negative: behind it); between
 * rows it is interpolated linearly, beyond the end rows they hold. n_rows = 0 is fresh soil. */
offroad_status offroad_wheel_set_soil_history(offroad_wheel* wheel, const offroad_soil_row* rows, int n_rows,
                                              double first_m, double spacing_m);

/* A patch of the caller's terrain (deepest_m, pressure_Pa in; all three out) pressed by this tyre to
 * sinkage_m: loaded on along eq. 3.2 past its deepest point, unchanged within it (an elastic
 * reload). rut_m is the rut it leaves once unloaded, z_u - p_u / k_u (Wong). A hard surface keeps
 * nothing: the patch stays as it was. */
typedef struct offroad_soil_cell {
  double deepest_m;
  double pressure_Pa;
  double rut_m;
} offroad_soil_cell;
offroad_status offroad_soil_press(const offroad_tyre* tyre, offroad_soil_cell* cell, double sinkage_m);

#ifdef __cplusplus
}
#endif

#endif /* OFFROAD_TYRE_H */
