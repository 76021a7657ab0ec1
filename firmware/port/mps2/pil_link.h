/**
 * @file pil_link.h
 * @brief The image's end of the PIL link (framing of pil_proto.h on UART0).
 */
#ifndef PIL_LINK_H
#define PIL_LINK_H

#include <stdbool.h>
#include <stdint.h>

#include "pil_proto.h"

/**
 * Waits for the next frame and copies its payload to buf (PIL_PAYLOAD_MAX
 * bytes). Returns true with *len set, or false when the frame was too long
 * or its CRC did not match (the payload is then not to be used).
 */
bool pil_link_recv(uint8_t *buf, uint16_t *len);

/** Sends one frame carrying len bytes of payload. */
void pil_link_send(const uint8_t *buf, uint16_t len);

#endif /* PIL_LINK_H */
