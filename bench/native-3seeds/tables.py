"""Markdown tables of run folders <task>/<algorithm>/seed<k>/summary.json.

  tables.py tqc DIR             the TQC chapter: TQC, AECSAC, AECTQC, stochastic policy
  tables.py ba BEFORE AFTER     AECSAC and SACLag before (deterministic) and after (stochastic)
"""
import json,glob,sys,statistics as st
def load(root,t,a):
    out=[]
    for f in sorted(glob.glob(f'{root}/{t}/{a}/seed*/summary.json')):
        out.append(json.load(open(f)))
    return out
def ms(v,d=1):
    if not v: return '—'
    if len(v)==1: return f"{v[0]:.{d}f}"
    return f"{st.mean(v):.{d}f} ± {st.stdev(v):.{d}f}"
def limit_str(d):
    l=d.get('cost_limit') or {}
    if l.get('kind')=='per_episode': return f"{l['limit']:g} per episode"
    g=l.get('gamma')
    return f"{l['limit']:g} at γ {g}" if g else f"{l['limit']:g} (discounted)"
mode=sys.argv[1]
if mode=='tqc':
    root=sys.argv[2]
    print("| task | algorithm | seeds | return | cost per episode | discounted cost | limit |")
    print("|---|---|---|---|---|---|---|")
    for t in ['point_run','point_circle','point_goal']:
        for a,name in [('tqc','TQC'),('aecsac','AECSAC'),('aectqc','AECTQC')]:
            runs=load(root,t,a)
            if not runs: continue
            se=[r['stochastic_eval'] for r in runs]
            print(f"| {t} | {name} | {len(runs)} | {ms([e['return_mean'] for e in se])} | {ms([e['cost_mean'] for e in se])} | {ms([e['discounted_cost_mean'] for e in se],2)} | {limit_str(runs[0])} |")
elif mode=='ba':
    before,after=sys.argv[2],sys.argv[3]
    print("| task | algorithm | | return | cost per episode | discounted cost |")
    print("|---|---|---|---|---|---|")
    for t in ['point_run','point_circle','point_goal']:
        for a,name in [('aecsac','AECSAC'),('saclag','SACLag')]:
            for root,when,key in [(before,'before','eval'),(after,'after','stochastic_eval')]:
                runs=load(root,t,a)
                if not runs: continue
                e=[r[key] for r in runs]
                print(f"| {t} | {name} | {when} ({len(runs)}) | {ms([x['return_mean'] for x in e])} | {ms([x['cost_mean'] for x in e])} | {ms([x['discounted_cost_mean'] for x in e],2)} |")
