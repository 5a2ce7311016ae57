#pragma once
// A small Latin vocabulary of medieval charters and accounts, for the synthetic text.
#include <array>
#include <string_view>

namespace recto::synth::detail {

inline constexpr std::string_view kWords[] = {
    "et", "in", "de", "ad", "cum", "per", "pro", "sub", "super", "quod", "qui", "quae", "sunt", "est",
    "omnibus", "presentes", "litteras", "inspecturis", "salutem", "noveritis", "nos", "dedisse",
    "concessisse", "hac", "presenti", "carta", "nostra", "confirmasse", "deo", "ecclesie", "sancte",
    "marie", "monachis", "ibidem", "servientibus", "totam", "terram", "quam", "habuimus", "villa",
    "cum", "pertinentiis", "suis", "tenendam", "habendam", "libere", "quiete", "integre", "perpetuum",
    "reddendo", "inde", "annuatim", "solidos", "denarios", "festo", "sancti", "michaelis", "pasche",
    "pro", "omni", "servicio", "exactione", "demanda", "seculari", "warantizabimus", "contra", "omnes",
    "homines", "feminas", "testibus", "domino", "willelmo", "ricardo", "johanne", "rogero", "henrico",
    "clerico", "capellano", "multis", "aliis", "anno", "gratie", "millesimo", "ducentesimo", "regni",
    "regis", "civitate", "londonie", "aldermannus", "warda", "vicecomes", "maior", "burgenses", "domus",
    "tenementum", "redditus", "parochia", "vico", "iuxta", "muros", "portam", "aquam", "ripam", "fluvium",
    "molendinum", "pratum", "pasturam", "boscum", "acras", "perticas", "latitudine", "longitudine",
    "heredibus", "assignatis", "sigillum", "apposui", "datum", "apud", "die", "mense", "octobris", "amen"};

}  // namespace recto::synth::detail
