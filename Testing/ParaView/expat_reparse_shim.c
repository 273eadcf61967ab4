// SPDX-FileCopyrightText: Copyright (c) 2026 the Curvilinear Volume authors
// SPDX-License-Identifier: BSD-3-Clause
/* Preloaded (LD_PRELOAD) into the ParaView processes of the tests: gives every libexpat
   parser reparse deferral off, the setting VTK 9.2's XML readers need. Debian 12's
   libexpat (2.5.0+deb12u2 and later) turns it on, and ParaView's own data movement
   between MPI ranks (geometry redistributed for ordered compositing, serialized as VTK
   XML) then fails with "not well-formed" / "junk after document element". Test support
   only: it changes no parsing result, only when expat parses what it is given. Older
   libexpat builds (2.5.0-1+deb12u1) have neither the deferral nor the function that turns
   it off, so the function is looked up when first needed and the shim does nothing
   without it. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <expat.h>

typedef XML_Parser (*Create)(const XML_Char*);
typedef XML_Parser (*CreateNS)(const XML_Char*, XML_Char);
typedef XML_Parser (*CreateMM)(const XML_Char*, const XML_Memory_Handling_Suite*, const XML_Char*);
typedef XML_Bool (*Reset)(XML_Parser, const XML_Char*);
typedef XML_Bool (*SetDeferral)(XML_Parser, XML_Bool);

static XML_Parser NoDeferral(XML_Parser parser)
{
  SetDeferral setDeferral = (SetDeferral)dlsym(RTLD_DEFAULT, "XML_SetReparseDeferralEnabled");
  if (parser && setDeferral)
  {
    setDeferral(parser, XML_FALSE);
  }
  return parser;
}

XML_Parser XML_ParserCreate(const XML_Char* encoding)
{
  Create real = (Create)dlsym(RTLD_NEXT, "XML_ParserCreate");
  return NoDeferral(real(encoding));
}

XML_Parser XML_ParserCreateNS(const XML_Char* encoding, XML_Char separator)
{
  CreateNS real = (CreateNS)dlsym(RTLD_NEXT, "XML_ParserCreateNS");
  return NoDeferral(real(encoding, separator));
}

XML_Parser XML_ParserCreate_MM(
  const XML_Char* encoding, const XML_Memory_Handling_Suite* memory, const XML_Char* separator)
{
  CreateMM real = (CreateMM)dlsym(RTLD_NEXT, "XML_ParserCreate_MM");
  return NoDeferral(real(encoding, memory, separator));
}

XML_Bool XML_ParserReset(XML_Parser parser, const XML_Char* encoding)
{
  Reset real = (Reset)dlsym(RTLD_NEXT, "XML_ParserReset");
  const XML_Bool done = real(parser, encoding);
  NoDeferral(parser);
  return done;
}
