"""One module per campaign family; `gateway.faults.catalog` gathers them."""
