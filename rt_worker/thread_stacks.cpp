#include "rt_worker/thread_stacks.h"

#include <pthread.h>

#include <cstring>

#include "rt_worker/sanitizer_build.h"

namespace hil::rt {

std::string limit_default_thread_stack(std::size_t bytes) {
    if (kSanitizerBuild) return {};
    pthread_attr_t attr;
    int error = pthread_getattr_default_np(&attr);
    if (error == 0) {
        error = pthread_attr_setstacksize(&attr, bytes);
        if (error == 0) error = pthread_setattr_default_np(&attr);
        pthread_attr_destroy(&attr);
    }
    return error == 0 ? std::string()
                      : "default thread stack unchanged: " + std::string(std::strerror(error));
}

std::size_t current_thread_stack_bytes() {
    pthread_attr_t attr;
    if (pthread_getattr_np(pthread_self(), &attr) != 0) return 0;
    std::size_t bytes = 0;
    pthread_attr_getstacksize(&attr, &bytes);
    pthread_attr_destroy(&attr);
    return bytes;
}

}  // namespace hil::rt
