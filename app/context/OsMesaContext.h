// OSMesa context: Mesa rendering into client memory, no display of any kind.
#pragma once

#include "context/HeadlessContext.h"

#include <vector>

namespace rt {

class OsMesaContext final : public HeadlessContext {
public:
    explicit OsMesaContext(GlProfile profile);
    ~OsMesaContext() override;

    void makeCurrent() override;
    void doneCurrent() override;
    GlProcResolver resolver() const override;
    Backend backend() const override { return Backend::OsMesa; }

private:
    void *m_context = nullptr; // OSMesaContext
    std::vector<unsigned char> m_buffer; // the tiny colour buffer OSMesa insists on; we draw to FBOs
};

} // namespace rt
