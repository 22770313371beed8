; arm_anchor: no module to insert or substitute; the topology of kernel.l is the whole space
()
