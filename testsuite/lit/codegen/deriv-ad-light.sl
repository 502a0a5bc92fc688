// --deriv=ad: L, Cl and Ol are set per light inside illuminance; their
// derivatives are input derivatives the host puts in each light (lt->at_du_L,
// lt->at_dv_Cl, ...: a built-in light's exact ones, the whole real line for a
// compiled light, whose outputs the host cannot differentiate), with no warning.
// RUN: %slc --mode=point --deriv=ad %s -o %t.c 2>&1 | count 0
// RUN: FileCheck %s --check-prefix=POINT < %t.c
// RUN: %cc -c %t.c -o %t.o
// RUN: %slc --mode=ia --deriv=ad %s 2>/dev/null | FileCheck %s --check-prefix=IA
// POINT-DAG: = lt->at_du_L;
// POINT-DAG: = lt->at_dv_Cl;
// POINT-NOT: st->at_du->L
// POINT-NOT: NAN
// IA-DAG: = lt->at_du_L;
// IA-DAG: = lt->at_dv_Cl;
// IA-NOT: slrt_ia_entire_v3()
surface lightderiv()
{
    float a = 0;
    illuminance(P) {
        a += Du(L . N) + Dv(comp(Cl, 0));
    }
    Ci = a;
}
