/* FANN peer (double-precision libdoublefann): the 3x5x1 net with tanh
 * hidden units (FANN_SIGMOID_SYMMETRIC, steepness 1: tanh(x)) and a linear
 * output (FANN_LINEAR, steepness 1), full batch, started from the same
 * initial parameters as every peer, trained by FANN_TRAIN_RPROP (FANN's
 * default) or FANN_TRAIN_BATCH (plain batch gradient descent, learning
 * rate 0.7, FANN's default) with FANN's default parameters, except the
 * error function: linear, so both minimise the plain MSE.
 *
 *   fann_peer DIR rprop|batch MAX_CPU_S
 *
 * Prints "trainer,seed,epoch,cpu_s,mse": the MSE fann_train_epoch reports
 * (measured during the epoch's forward pass, i.e. at the top of the epoch)
 * and the process CPU seconds spent training until then. Built and run by
 * run_peers.sh. */

#include <doublefann.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#define MAX_EPOCHS 1000000
#define NUM_PARAMS 26

static double cpu_seconds(void) {
  struct timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static struct fann_train_data *read_train(const char *path) {
  FILE *f = fopen(path, "r");
  if (f == NULL) return NULL;
  char line[512];
  unsigned n = 0;
  if (fgets(line, sizeof line, f) == NULL) return NULL; /* header */
  while (fgets(line, sizeof line, f) != NULL) ++n;
  rewind(f);
  if (fgets(line, sizeof line, f) == NULL) return NULL;
  struct fann_train_data *d = fann_create_train(n, 3, 1);
  for (unsigned i = 0; i < n; ++i) {
    if (fscanf(f, "%lf,%lf,%lf,%lf", &d->input[i][0], &d->input[i][1], &d->input[i][2],
               &d->output[i][0]) != 4) {
      fprintf(stderr, "%s line %u: malformed\n", path, i + 2);
      return NULL;
    }
  }
  fclose(f);
  return d;
}

/* gyrocomp's flat layout (core/nn/network.h): W1 5x3 column-major
 * (p[c*5 + r] = weight from input c to hidden r), b1, W2 (p[20 + r]), b2.
 * FANN neurons: inputs 0..2 and bias 3; hidden 4..8 and bias 9; output 10. */
static void set_params(struct fann *ann, const double *p) {
  for (int r = 0; r < 5; ++r) {
    for (int c = 0; c < 3; ++c) fann_set_weight(ann, c, 4 + r, p[c * 5 + r]);
    fann_set_weight(ann, 3, 4 + r, p[15 + r]);
    fann_set_weight(ann, 4 + r, 10, p[20 + r]);
  }
  fann_set_weight(ann, 9, 10, p[25]);
}

int main(int argc, char **argv) {
  if (argc != 4 || (strcmp(argv[2], "rprop") != 0 && strcmp(argv[2], "batch") != 0)) {
    fprintf(stderr, "usage: fann_peer DIR rprop|batch MAX_CPU_S\n");
    return 2;
  }
  const int rprop = strcmp(argv[2], "rprop") == 0;
  const double max_cpu_s = atof(argv[3]);
  char path[4096];
  snprintf(path, sizeof path, "%s/train.csv", argv[1]);
  struct fann_train_data *data = read_train(path);
  snprintf(path, sizeof path, "%s/init.csv", argv[1]);
  FILE *init = fopen(path, "r");
  if (data == NULL || init == NULL) {
    fprintf(stderr, "cannot read %s/train.csv or init.csv\n", argv[1]);
    return 1;
  }
  char line[8192];
  if (fgets(line, sizeof line, init) == NULL) return 1; /* header */
  double *cpu = malloc(sizeof(double) * MAX_EPOCHS);
  double *mse = malloc(sizeof(double) * MAX_EPOCHS);
  printf("trainer,seed,epoch,cpu_s,mse\n");
  while (fgets(line, sizeof line, init) != NULL) {
    double p[NUM_PARAMS];
    char *s = line;
    const long seed = strtol(s, &s, 10);
    for (int k = 0; k < NUM_PARAMS; ++k) p[k] = strtod(s + 1, &s);

    struct fann *ann = fann_create_standard(3, 3, 5, 1);
    fann_set_activation_function_hidden(ann, FANN_SIGMOID_SYMMETRIC);
    fann_set_activation_steepness_hidden(ann, 1.0);
    fann_set_activation_function_output(ann, FANN_LINEAR);
    fann_set_activation_steepness_output(ann, 1.0);
    fann_set_training_algorithm(ann, rprop ? FANN_TRAIN_RPROP : FANN_TRAIN_BATCH);
    /* The plain MSE gradient; FANN's default FANN_ERRORFUNC_TANH would
     * train on atanh-stretched errors, i.e. on another loss. */
    fann_set_train_error_function(ann, FANN_ERRORFUNC_LINEAR);
    set_params(ann, p);

    int epochs = 0;
    const double start = cpu_seconds();
    while (epochs < MAX_EPOCHS) {
      const double e = fann_train_epoch(ann, data);
      cpu[epochs] = cpu_seconds() - start;
      mse[epochs] = e;
      ++epochs;
      if (cpu[epochs - 1] > max_cpu_s) break;
    }
    /* MSE of epoch k is measured before its update: it belongs to the top
     * of epoch k, when cpu[k - 1] seconds had been spent (0 for k = 0). */
    for (int k = 0; k < epochs; ++k) {
      printf("fann-%s,%ld,%d,%.6f,%.17g\n", argv[2], seed, k, k == 0 ? 0.0 : cpu[k - 1], mse[k]);
    }
    fann_destroy(ann);
  }
  fclose(init);
  fann_destroy_train(data);
  free(cpu);
  free(mse);
  return 0;
}
