/* The FMI 2.0 C interface that HIL Bench's FMUs and its importer use, written from the
   published FMI 2.0.x standard (sections 2.1.2-2.1.5 and 4.2): the platform types, the
   callback structure and the function signatures of Co-Simulation. Plain C so that an FMU
   written in C (tests/fmi/) includes it as well as the C++ exporter and importer. */
#ifndef HILBENCH_FMI2_API_H
#define HILBENCH_FMI2_API_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Platform types of the "default" platform (fmi2GetTypesPlatform returns "default"). */
typedef void* fmi2Component;
typedef void* fmi2ComponentEnvironment;
typedef void* fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum {
    fmi2DoStepStatus,
    fmi2PendingStatus,
    fmi2LastSuccessfulTime,
    fmi2Terminated
} fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment environment, fmi2String instance_name,
                                   fmi2Status status, fmi2String category, fmi2String message, ...);
typedef void* (*fmi2CallbackAllocateMemory)(size_t count, size_t size);
typedef void (*fmi2CallbackFreeMemory)(void* memory);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment environment, fmi2Status status);

typedef struct {
    fmi2CallbackLogger logger;
    fmi2CallbackAllocateMemory allocateMemory;
    fmi2CallbackFreeMemory freeMemory;
    fmi2StepFinished stepFinished;
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

/* The functions, as pointer types (what an importer looks up with dlsym) ... */
typedef const char* fmi2GetTypesPlatformTYPE(void);
typedef const char* fmi2GetVersionTYPE(void);
typedef fmi2Status fmi2SetDebugLoggingTYPE(fmi2Component c, fmi2Boolean logging_on,
                                           size_t n_categories, const fmi2String categories[]);
typedef fmi2Component fmi2InstantiateTYPE(fmi2String instance_name, fmi2Type type, fmi2String guid,
                                          fmi2String resource_location,
                                          const fmi2CallbackFunctions* functions,
                                          fmi2Boolean visible, fmi2Boolean logging_on);
typedef void fmi2FreeInstanceTYPE(fmi2Component c);
typedef fmi2Status fmi2SetupExperimentTYPE(fmi2Component c, fmi2Boolean tolerance_defined,
                                           fmi2Real tolerance, fmi2Real start_time,
                                           fmi2Boolean stop_time_defined, fmi2Real stop_time);
typedef fmi2Status fmi2EnterInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2ExitInitializationModeTYPE(fmi2Component c);
typedef fmi2Status fmi2TerminateTYPE(fmi2Component c);
typedef fmi2Status fmi2ResetTYPE(fmi2Component c);
typedef fmi2Status fmi2GetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                   fmi2Real value[]);
typedef fmi2Status fmi2GetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      fmi2Integer value[]);
typedef fmi2Status fmi2GetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      fmi2Boolean value[]);
typedef fmi2Status fmi2GetStringTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                     fmi2String value[]);
typedef fmi2Status fmi2SetRealTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                   const fmi2Real value[]);
typedef fmi2Status fmi2SetIntegerTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      const fmi2Integer value[]);
typedef fmi2Status fmi2SetBooleanTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                      const fmi2Boolean value[]);
typedef fmi2Status fmi2SetStringTYPE(fmi2Component c, const fmi2ValueReference vr[], size_t n,
                                     const fmi2String value[]);
typedef fmi2Status fmi2GetFMUstateTYPE(fmi2Component c, fmi2FMUstate* state);
typedef fmi2Status fmi2SetFMUstateTYPE(fmi2Component c, fmi2FMUstate state);
typedef fmi2Status fmi2FreeFMUstateTYPE(fmi2Component c, fmi2FMUstate* state);
typedef fmi2Status fmi2SerializedFMUstateSizeTYPE(fmi2Component c, fmi2FMUstate state,
                                                  size_t* size);
typedef fmi2Status fmi2SerializeFMUstateTYPE(fmi2Component c, fmi2FMUstate state, fmi2Byte bytes[],
                                             size_t size);
typedef fmi2Status fmi2DeSerializeFMUstateTYPE(fmi2Component c, const fmi2Byte bytes[], size_t size,
                                               fmi2FMUstate* state);
typedef fmi2Status fmi2GetDirectionalDerivativeTYPE(fmi2Component c,
                                                    const fmi2ValueReference unknown[],
                                                    size_t n_unknown,
                                                    const fmi2ValueReference known[],
                                                    size_t n_known, const fmi2Real dv_known[],
                                                    fmi2Real dv_unknown[]);
typedef fmi2Status fmi2SetRealInputDerivativesTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                                   size_t n, const fmi2Integer order[],
                                                   const fmi2Real value[]);
typedef fmi2Status fmi2GetRealOutputDerivativesTYPE(fmi2Component c, const fmi2ValueReference vr[],
                                                    size_t n, const fmi2Integer order[],
                                                    fmi2Real value[]);
typedef fmi2Status fmi2DoStepTYPE(fmi2Component c, fmi2Real current_point, fmi2Real step_size,
                                  fmi2Boolean no_set_state_prior_to_current_point);
typedef fmi2Status fmi2CancelStepTYPE(fmi2Component c);
typedef fmi2Status fmi2GetStatusTYPE(fmi2Component c, const fmi2StatusKind kind, fmi2Status* value);
typedef fmi2Status fmi2GetRealStatusTYPE(fmi2Component c, const fmi2StatusKind kind,
                                         fmi2Real* value);
typedef fmi2Status fmi2GetIntegerStatusTYPE(fmi2Component c, const fmi2StatusKind kind,
                                            fmi2Integer* value);
typedef fmi2Status fmi2GetBooleanStatusTYPE(fmi2Component c, const fmi2StatusKind kind,
                                            fmi2Boolean* value);
typedef fmi2Status fmi2GetStringStatusTYPE(fmi2Component c, const fmi2StatusKind kind,
                                           fmi2String* value);

/* ... and as the declarations an FMU exports (visible, C linkage). */
#define HILBENCH_FMI2_EXPORT __attribute__((visibility("default")))
HILBENCH_FMI2_EXPORT fmi2GetTypesPlatformTYPE fmi2GetTypesPlatform;
HILBENCH_FMI2_EXPORT fmi2GetVersionTYPE fmi2GetVersion;
HILBENCH_FMI2_EXPORT fmi2SetDebugLoggingTYPE fmi2SetDebugLogging;
HILBENCH_FMI2_EXPORT fmi2InstantiateTYPE fmi2Instantiate;
HILBENCH_FMI2_EXPORT fmi2FreeInstanceTYPE fmi2FreeInstance;
HILBENCH_FMI2_EXPORT fmi2SetupExperimentTYPE fmi2SetupExperiment;
HILBENCH_FMI2_EXPORT fmi2EnterInitializationModeTYPE fmi2EnterInitializationMode;
HILBENCH_FMI2_EXPORT fmi2ExitInitializationModeTYPE fmi2ExitInitializationMode;
HILBENCH_FMI2_EXPORT fmi2TerminateTYPE fmi2Terminate;
HILBENCH_FMI2_EXPORT fmi2ResetTYPE fmi2Reset;
HILBENCH_FMI2_EXPORT fmi2GetRealTYPE fmi2GetReal;
HILBENCH_FMI2_EXPORT fmi2GetIntegerTYPE fmi2GetInteger;
HILBENCH_FMI2_EXPORT fmi2GetBooleanTYPE fmi2GetBoolean;
HILBENCH_FMI2_EXPORT fmi2GetStringTYPE fmi2GetString;
HILBENCH_FMI2_EXPORT fmi2SetRealTYPE fmi2SetReal;
HILBENCH_FMI2_EXPORT fmi2SetIntegerTYPE fmi2SetInteger;
HILBENCH_FMI2_EXPORT fmi2SetBooleanTYPE fmi2SetBoolean;
HILBENCH_FMI2_EXPORT fmi2SetStringTYPE fmi2SetString;
HILBENCH_FMI2_EXPORT fmi2GetFMUstateTYPE fmi2GetFMUstate;
HILBENCH_FMI2_EXPORT fmi2SetFMUstateTYPE fmi2SetFMUstate;
HILBENCH_FMI2_EXPORT fmi2FreeFMUstateTYPE fmi2FreeFMUstate;
HILBENCH_FMI2_EXPORT fmi2SerializedFMUstateSizeTYPE fmi2SerializedFMUstateSize;
HILBENCH_FMI2_EXPORT fmi2SerializeFMUstateTYPE fmi2SerializeFMUstate;
HILBENCH_FMI2_EXPORT fmi2DeSerializeFMUstateTYPE fmi2DeSerializeFMUstate;
HILBENCH_FMI2_EXPORT fmi2GetDirectionalDerivativeTYPE fmi2GetDirectionalDerivative;
HILBENCH_FMI2_EXPORT fmi2SetRealInputDerivativesTYPE fmi2SetRealInputDerivatives;
HILBENCH_FMI2_EXPORT fmi2GetRealOutputDerivativesTYPE fmi2GetRealOutputDerivatives;
HILBENCH_FMI2_EXPORT fmi2DoStepTYPE fmi2DoStep;
HILBENCH_FMI2_EXPORT fmi2CancelStepTYPE fmi2CancelStep;
HILBENCH_FMI2_EXPORT fmi2GetStatusTYPE fmi2GetStatus;
HILBENCH_FMI2_EXPORT fmi2GetRealStatusTYPE fmi2GetRealStatus;
HILBENCH_FMI2_EXPORT fmi2GetIntegerStatusTYPE fmi2GetIntegerStatus;
HILBENCH_FMI2_EXPORT fmi2GetBooleanStatusTYPE fmi2GetBooleanStatus;
HILBENCH_FMI2_EXPORT fmi2GetStringStatusTYPE fmi2GetStringStatus;

#ifdef __cplusplus
}
#endif

#endif
