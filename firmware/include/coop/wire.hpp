#pragma once
// Umbrella header of the negotiation wire format (heap-free, header-only).
#include "coop/wire/authenticator.hpp"
#include "coop/wire/byte_io.hpp"
#include "coop/wire/codec.hpp"
#include "coop/wire/drop_reason.hpp"
#include "coop/wire/messages.hpp"
