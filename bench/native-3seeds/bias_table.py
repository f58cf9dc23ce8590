"""The bias over training (the paper's Figure 6 as a table): probe/c_bias of
AECSAC (aec) and its w/o-AEC ablation (mean), binned by 4k steps, mean and std
over seeds.  bias_table.py DIR
"""
import csv,glob,sys,statistics as st
root=sys.argv[1]
def load(f):
    rows=list(csv.DictReader(open(f)))
    return [(int(r['step']),float(r['probe/c_bias'])) for r in rows if r.get('probe/c_bias')]
edges=[4000,8000,12000,16000,20000]
print("| task | reducer | " + " | ".join(f"≤ {e//1000}k" for e in edges) + " | mean \\|δ\\| after 10k |")
print("|---|---|" + "---|"*len(edges) + "---|")
for t in ['point_run','point_circle','point_goal']:
    for a,name in [('aecsac','aec'),('aecsac_no_aec','mean')]:
        fs=sorted(glob.glob(f'{root}/{t}/{a}/seed*/metrics.csv'))
        series=[load(f) for f in fs]
        cells=[]
        lo=0
        for e in edges:
            per_seed=[st.mean([v for s,v in cb if lo<s<=e]) for cb in series if any(lo<s<=e for s,_ in cb)]
            cells.append(f"{st.mean(per_seed):+.2f} ± {st.stdev(per_seed):.2f}" if len(per_seed)>1 else '—')
            lo=e
        late=[st.mean([abs(v) for s,v in cb if s>10000]) for cb in series]
        print(f"| {t} | `{name}` | "+" | ".join(cells)+f" | {st.mean(late):.2f} ± {st.stdev(late):.2f} |")
