# idl/: what goes on the wire and how Cyclone is set up, as data.
#
#   antsar.idl        the topic types (idlc generates idl/antsar.h and .c
#                     into the build tree)
#   cyclonedds.xml    the loopback-only Cyclone configuration, embedded into
#                     antsar_dds (launcher/dds/config.cc) at build time
#
#   antsar_idl        idlc's output, compiled into antsar_dds only (never link
#                     it elsewhere: its .c would be compiled twice).
#
# The generated types are used only by launcher/dds/ and the process classes
# above it (launcher/nodes/), never by world/, agent/, relay/ or the
# simulation core, which build with ANTSAR_DDS=OFF.

idlc_generate(TARGET antsar_idl
  FILES antsar.idl
  WARNINGS no-implicit-extensibility)
