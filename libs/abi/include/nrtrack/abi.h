/* SPDX-License-Identifier: BSD-3-Clause */
/*
 * nrtrack/abi.h — the versioned C ABI between nrtrack and its plugins.
 *
 * A plugin is a shared library that exports one function,
 *
 *     const nrtrack_plugin* nrtrack_plugin_entry(void);
 *
 * returning a static descriptor. The host reads `abi_version` first and refuses the file when it
 * differs from NRTRACK_ABI_VERSION, so that field (and `struct_size`) stays first forever.
 *
 * Growth without a version bump: the descriptor and both vtables start with the size the plugin
 * saw (`struct_size`). New optional functions are only ever appended, and the host reads a field
 * only when it lies within that size (older plugins: the field is absent, as if NULL). Changing
 * or removing a field, or making a new one required, bumps NRTRACK_ABI_VERSION.
 *
 * Conventions shared by every function here:
 *  - all arrays are plain doubles; matrices are column-major (Eigen's default), so a host or a
 *    controller can wrap them with Eigen::Map without copying;
 *  - functions returning int return 0 on success and non-zero on failure, and fill a
 *    nrtrack_error where one is offered;
 *  - no function throws (C++ plugins must catch at the boundary) and none keeps a pointer it was
 *    handed after it returns, except `create`, which may keep the vehicle model it is given (the
 *    host guarantees the vehicle outlives the controller).
 *
 * Most plugin authors never touch this file directly: the nrtrack/sdk headers turn a small C++ class
 * into a descriptor.
 */
#ifndef NRTRACK_ABI_H
#define NRTRACK_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/* 2: vtables carry struct_size (1 had none). */
#define NRTRACK_ABI_VERSION 2u
#define NRTRACK_ENTRY_SYMBOL "nrtrack_plugin_entry"
/* Upper bound on tangent directions in one nrtrack_vehicle_vtable::jvp call. */
#define NRTRACK_MAX_TANGENTS 16
/* Outputs every vehicle tracks: x, y, z (m, world frame) and yaw (rad), in that order, as the
 * trajectories and nrtrack_reference give them. nrtrack_vehicle_info::ny must equal it (the host
 * refuses any other value); the field stays so that the ABI can grow other output sets. */
#define NRTRACK_NY 4

#if defined(_WIN32)
#define NRTRACK_EXPORT __declspec(dllexport)
#else
#define NRTRACK_EXPORT __attribute__((visibility("default")))
#endif

typedef enum nrtrack_kind { NRTRACK_KIND_VEHICLE = 1, NRTRACK_KIND_CONTROLLER = 2 } nrtrack_kind;

/* What went wrong, filled by a plugin. `key` names the offending parameter (empty if none), so the
 * host can point at the file and line where the user wrote it. */
typedef struct nrtrack_error {
  char key[64];
  char message[512];
} nrtrack_error;

/* ---------------------------------------------------------------------------------------------
 * Parameters. Each plugin publishes a schema; the host reads YAML, validates it against the
 * schema (unknown keys, counts, ranges, choices, all reported with file and line) and hands the
 * plugin one nrtrack_param_value per schema entry, in schema order.
 * ------------------------------------------------------------------------------------------- */
typedef enum nrtrack_param_type {
  NRTRACK_PARAM_REAL = 0,   /* any double in [min, max] */
  NRTRACK_PARAM_INT = 1,    /* an integer in [min, max] */
  NRTRACK_PARAM_BOOL = 2,   /* 0 or 1 (YAML true/false) */
  NRTRACK_PARAM_CHOICE = 3  /* one of `choices`; the value is its index */
} nrtrack_param_type;

typedef struct nrtrack_param_spec {
  const char* key;
  nrtrack_param_type type;
  int count;               /* values expected; 0 = any positive length (the plugin checks it) */
  const double* defaults;  /* default_count values */
  int default_count;
  double min, max;         /* inclusive range of every value */
  const char* choices;     /* CHOICE only: names separated by '|' */
  const char* unit;        /* SI unit, e.g. "kg", "s", "N", "rad/s"; "" if dimensionless */
  const char* help;        /* one line for `nrtrack plugins --params` and --help */
} nrtrack_param_spec;

typedef struct nrtrack_param_value {
  const double* values;
  int count;
} nrtrack_param_value;

/* ---------------------------------------------------------------------------------------------
 * Vehicles: x' = f(x, u) and its exact derivatives.
 * ------------------------------------------------------------------------------------------- */
typedef struct nrtrack_vehicle_info {
  int nx, nu, ny; /* ny == NRTRACK_NY */
  const char* const* state_names;  /* nx, e.g. "vx"; used as CSV column names */
  const char* const* state_units;  /* nx */
  const char* const* input_names;  /* nu */
  const char* const* input_units;  /* nu */
  const int* output_state;         /* ny: state index of each tracked output (x, y, z, yaw) */
  const int* output_is_angle;      /* ny: 1 where errors in that output are wrapped to (-pi, pi] */
  const double* state_limit;       /* nx: |x_i| beyond this means divergence; 0 = no limit */
  const char* trajectory_set;      /* built-in trajectory family that fits, e.g. "blimp" */
} nrtrack_vehicle_info;

/* What `emit_c` is asked to produce. */
typedef struct nrtrack_codegen_request {
  const char* prefix;   /* symbol prefix, e.g. "blimp_" -> blimp_f(), blimp_jacobian() */
  int single_precision; /* 1: float, 0: double */
} nrtrack_codegen_request;

typedef struct nrtrack_vehicle_vtable {
  uint32_t struct_size; /* sizeof(nrtrack_vehicle_vtable) as the plugin saw it */
  void* (*create)(const nrtrack_param_value* params, nrtrack_error* err);
  void (*destroy)(void* self);
  /* xdot = f(x, u). */
  int (*f)(void* self, const double* x, const double* u, double* xdot);
  /* Forward mode: for k <= NRTRACK_MAX_TANGENTS directions (dx_j, du_j), stored as columns of
   * dx (nx by k) and du (nu by k), returns xdot = f(x, u) and dxdot_j = A dx_j + B du_j. */
  int (*jvp)(void* self, const double* x, const double* u, int k, const double* dx,
             const double* du, double* xdot, double* dxdot);
  /* A = df/dx (nx by nx) and B = df/du (nx by nu); xdot may be NULL. */
  int (*jacobian)(void* self, const double* x, const double* u, double* xdot, double* A,
                  double* B);
  /* A resting state and input whose outputs equal y (ny values): e.g. the quadrotor hovering
   * at y with thrust m g. */
  int (*equilibrium)(void* self, const double* y, double* x, double* u);
  /* xdot = f(x, u) with an external force (N, world frame) acting at the vehicle's reference
   * point: how `simulate` applies wind and gusts. May be NULL (no disturbance support). */
  int (*f_ext)(void* self, const double* x, const double* u, const double* force_world,
               double* xdot);
  /* Code generation: writes self-contained C for f and its Jacobians, traced from the same
   * model definition, through `write` (called repeatedly with chunks of text). May be NULL. */
  int (*emit_c)(void* self, const nrtrack_codegen_request* request,
                void (*write)(void* ctx, const char* text, size_t length), void* ctx,
                nrtrack_error* err);
  /* The actuators' limits (nu each; +-INFINITY where none): `simulate` saturates every command
   * the plant receives at these, whatever a controller asks for. May be NULL (no limits). */
  int (*input_limits)(void* self, double* lo, double* hi);
  /* Appended (optional): the actuators' response, a first-order lag per input with time constant
   * tau (s, nu values; 0: the command acts at once). Plant-side: `simulate` filters every
   * saturated command through it before the vehicle's f; controllers do not see it. May be NULL
   * (no lag). */
  int (*input_lag)(void* self, double* tau);
} nrtrack_vehicle_vtable;

/* One vehicle instance, as handed to a controller. */
typedef struct nrtrack_vehicle_model {
  const nrtrack_vehicle_info* info;
  const nrtrack_vehicle_vtable* vt;
  void* self;
} nrtrack_vehicle_model;

/* ---------------------------------------------------------------------------------------------
 * Controllers.
 * ------------------------------------------------------------------------------------------- */
/* The reference, sampled at any time a controller asks for (lookahead, horizon nodes, ...).
 * r, rdot and rddot have ny entries each; rdot and rddot may be NULL. Angles are continuous
 * (unwrapped). Returns 0 on success. */
typedef struct nrtrack_reference {
  void* ctx;
  int ny;
  int (*sample)(void* ctx, double t, double* r, double* rdot, double* rddot);
} nrtrack_reference;

/* A named event counter a controller keeps (e.g. "damped_pinv", "budget_hits"). */
typedef struct nrtrack_counter {
  const char* name;
  double value;
} nrtrack_counter;

typedef struct nrtrack_controller_vtable {
  uint32_t struct_size; /* sizeof(nrtrack_controller_vtable) as the plugin saw it */
  void* (*create)(const nrtrack_param_value* params, const nrtrack_vehicle_model* model,
                  nrtrack_error* err);
  void (*destroy)(void* self);
  /* Control period in seconds (the controller's own configured rate); NaN when it cannot be
   * given (the host refuses anything but a positive finite period). */
  double (*period)(void* self);
  /* Start (or restart) at time t from state x with input u0 (nu values). */
  int (*reset)(void* self, double t, const double* x, const double* u0, nrtrack_error* err);
  /* One control tick at time t from the measured state x: writes the new command u (nu). Must
   * not allocate. A non-zero return means the command could not be computed at all. */
  int (*step)(void* self, double t, const double* x, const nrtrack_reference* ref, double* u,
              nrtrack_error* err);
  /* Input limits used for plots and saturation statistics (nu each; +-INFINITY if none). */
  int (*input_limits)(void* self, double* lo, double* hi);
  /* Writes up to `max` counters, returns how many there are; negative on failure. */
  int (*counters)(void* self, nrtrack_counter* out, int max);
} nrtrack_controller_vtable;

/* ---------------------------------------------------------------------------------------------
 * The descriptor returned by nrtrack_plugin_entry().
 * ------------------------------------------------------------------------------------------- */
/* A text file the plugin carries inside itself, so that its folder alone makes it usable
 * (docs/plugins.md, "Files a plugin ships"). A vehicle ships its controllers' defaults as
 * "controllers/<controller>.yaml" and its own trajectories as "trajectories/<name>.yaml" (or
 * .csv), in the formats of configs/ and of trajectory files. */
typedef struct nrtrack_shipped_file {
  const char* path;  /* relative, '/'-separated, e.g. "controllers/nr.yaml" */
  const char* text;  /* `length` bytes (not necessarily NUL-terminated) */
  size_t length;
} nrtrack_shipped_file;

typedef struct nrtrack_plugin {
  uint32_t abi_version;  /* NRTRACK_ABI_VERSION; must stay the first field */
  uint32_t struct_size;  /* sizeof(nrtrack_plugin) as the plugin saw it */
  nrtrack_kind kind;
  const char* name;      /* unique, [a-z0-9_]+, e.g. "blimp", "nr" */
  const char* version;   /* the plugin's own version, e.g. "1.0.0" */
  const char* description;
  const nrtrack_param_spec* params;
  int param_count;
  /* kind == NRTRACK_KIND_VEHICLE */
  const nrtrack_vehicle_info* vehicle;
  const nrtrack_vehicle_vtable* vehicle_vt;
  /* kind == NRTRACK_KIND_CONTROLLER: comma-separated vehicle names, or "*" for any vehicle */
  const char* supported_vehicles;
  const nrtrack_controller_vtable* controller_vt;
  /* Appended (optional, read only within struct_size): the files the plugin ships; NULL/0 if
   * none. nrtrack_add_plugin(... FILES ...) in CMake fills these from the plugin's folder. */
  const nrtrack_shipped_file* files;
  int file_count;
} nrtrack_plugin;

/* The descriptor's size before its first optional field: every plugin's struct_size is at
 * least this. */
#define NRTRACK_PLUGIN_MIN_SIZE (offsetof(nrtrack_plugin, files))

typedef const nrtrack_plugin* (*nrtrack_plugin_entry_fn)(void);

/* Whether a table of `size` bytes (its struct_size) holds `field` of struct `type`. */
#define NRTRACK_HAS_FIELD(size, type, field) \
  ((size) >= offsetof(type, field) + sizeof(((type*)0)->field))

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* NRTRACK_ABI_H */
