# No impairment: the link forwards as fast as it can (still accounts every byte).
name: lab
description: loopback lab, no latency, no loss, unlimited bandwidth
overhead_bytes: 0
